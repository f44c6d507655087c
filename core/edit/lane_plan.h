// Lane-graph edits applied to a run's products and the lanes re-planned on the edited graph
// (plan_lane_route: blocked edges left out, cost factors weigh lengths). The products a lane
// edit on product P re-makes: P (the edited LaneGraph), "lanes" (the re-planned routes, a
// LaneGraph of chains, as uav_lanes makes it) and "lane_files" (io::LaneFiles with the edits
// in the GeoJSON properties), the latter two only when the run made them or routes are set.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "edit/apply_edits.h"
#include "edit/grid_edit.h"
#include "model/lane_graph.h"
#include "model/lane_route.h"
#include "pipeline/product.h"

namespace agrimap::edit {

inline constexpr const char* kLanesProduct = "lanes";
inline constexpr const char* kLaneFilesProduct = "lane_files";

struct LanePlan {
  LaneGraph graph;                    // the edited graph
  std::vector<LaneRoute> routes;      // the re-planned lanes
  std::vector<std::string> warnings;  // "lane 2: no open route ...": lanes that were not planned
  double plan_ms = 0.0;               // [ms] applying the edits and planning, for the GUI's log
};

struct LaneEditsResult {
  std::vector<EditOutcome> outcomes;  // one per index given, in order
  std::optional<LanePlan> plan;       // absent when the product is missing or not a LaneGraph
};

// Applies the lane edits `indices` of `edits` (all on `product`) in order to the product's
// LaneGraph in `products` and re-plans: between the LaneRoutePoints of the edits when there
// are any, else between the ends of the chains of products["lanes"] (if there is one).
LaneEditsResult apply_lane_edits(const pipeline::ProductMap& products,
                                 const std::vector<Edit>& edits, const std::string& product,
                                 const std::vector<std::size_t>& indices);

// Puts a plan into `products`: `product` the edited graph, "lanes" and "lane_files" (see
// above), under keys derived from the originals and `edit_texts` (the edits as JSON lines).
void put_lane_plan(pipeline::ProductMap& products, const std::string& product, const LanePlan& plan,
                   const std::vector<std::string>& edit_texts);

}  // namespace agrimap::edit
