#include "edit/lane_plan.h"

#include <chrono>
#include <nlohmann/json.hpp>

#include "io/geo/lane_files.h"
#include "pipeline/hash.h"

namespace agrimap::edit {

LaneEditsResult apply_lane_edits(const pipeline::ProductMap& products,
                                 const std::vector<Edit>& edits, const std::string& product,
                                 const std::vector<std::size_t>& indices) {
  const auto t0 = std::chrono::steady_clock::now();
  LaneEditsResult r;
  auto fail_all = [&](const std::string& problem) {
    for (std::size_t i : indices) {
      EditOutcome o;
      o.index = i;
      o.what = describe(edits[i]);
      o.unit = "nodes and edges";
      o.problem = problem;
      r.outcomes.push_back(o);
    }
    return r;
  };
  auto p = products.find(product);
  if (p == products.end()) return fail_all("the run made no product '" + product + "'");
  const auto* graph = p->second.get<LaneGraph>();
  if (!graph) {
    return fail_all("product '" + product + "' is a " + p->second.type_name() +
                    ", not a lane graph");
  }
  LaneParts parts = to_parts(*graph);
  std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> ends;
  for (std::size_t i : indices) {
    const auto& lane = std::get<LaneEdit>(edits[i].op);
    EditOutcome o;
    o.index = i;
    o.what = describe(edits[i]);
    o.unit = "nodes and edges";
    auto n = apply_lane_edit(lane, parts);
    if (n.ok()) {
      o.applied = true;
      o.covered = o.changed = *n;
      if (const auto* rp = std::get_if<LaneRoutePoints>(&lane.op))
        ends.emplace_back(rp->start, rp->goal);
    } else {
      o.problem = n.error();
    }
    r.outcomes.push_back(o);
  }
  auto edited = to_graph(parts);
  if (!edited.ok()) return fail_all(edited.error());  // edits keep ids unique: not expected
  LanePlan plan;
  plan.graph = std::move(*edited);
  if (ends.empty()) {
    auto lanes = products.find(kLanesProduct);
    if (lanes != products.end() && lanes->second.get<LaneGraph>()) {
      ends = lane_chain_ends(*lanes->second.get<LaneGraph>());
    }
  }
  for (std::size_t i = 0; i < ends.size(); ++i) {
    auto route = plan_lane_route(plan.graph, ends[i].first, ends[i].second);
    if (route.ok()) {
      plan.routes.push_back(std::move(*route));
    } else {
      plan.warnings.push_back("lane " + std::to_string(i + 1) + ": " + route.error());
    }
  }
  plan.plan_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  r.plan = std::move(plan);
  return r;
}

void put_lane_plan(pipeline::ProductMap& products, const std::string& product, const LanePlan& plan,
                   const std::vector<std::string>& edit_texts) {
  auto key = [&](const std::string& name) {
    pipeline::Hasher h;
    auto it = products.find(name);
    h.add(it != products.end() ? it->second.key() : 0).add("lane edits").add(product);
    for (const auto& t : edit_texts) h.add(t);
    return h.digest();
  };
  const std::uint64_t graph_key = key(product);
  const std::uint64_t lanes_key = key(kLanesProduct), files_key = key(kLaneFilesProduct);
  const bool had_lanes = products.count(kLanesProduct) > 0;
  std::optional<GeoReference> crs;
  bool had_files = false;
  if (auto f = products.find(kLaneFilesProduct); f != products.end()) {
    if (const auto* e = f->second.get<pipeline::ExportablePtr>()) {
      if (const auto* lf = dynamic_cast<const io::LaneFiles*>(e->get())) {
        crs = lf->crs();
        had_files = true;
      }
    }
  }
  products[product] = pipeline::Product::make(plan.graph, graph_key);
  if (!had_lanes && plan.routes.empty()) return;
  products[kLanesProduct] =
      pipeline::Product::make(lanes_graph(plan.routes, plan.graph.frame_id), lanes_key);
  if (!had_files) return;
  nlohmann::json edits = nlohmann::json::array();
  for (const auto& t : edit_texts) edits.push_back(nlohmann::json::parse(t));
  std::vector<io::LaneFiles::Polyline> lanes;
  for (const auto& r : plan.routes) lanes.push_back(r.polyline);
  pipeline::ExportablePtr files =
      std::make_shared<io::LaneFiles>(plan.graph, std::move(lanes), crs, std::move(edits));
  products[kLaneFilesProduct] = pipeline::Product::make(std::move(files), files_key);
}

}  // namespace agrimap::edit
