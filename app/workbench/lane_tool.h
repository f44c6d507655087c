// The lane-graph tool on the 2D map view: each mode turns a click (or a drag) into one lane
// edit (core/edit/lane_edit.h), which names its node or edge by position:
//   select / move  drag a node; on release it snaps to the structure map's lane centre within
//                  the snap radius unless Shift is held
//   add node       click; delete node: click on a node
//   add edge       click the two nodes; delete / split / block / cost: click on an edge
//                  (block toggles; cost sets the factor of the settings)
//   start / goal   click the start, then the goal: a lane to plan
// draw_lane_graph() paints the graph for the view's overlay: edges grey, blocked edges red and
// dashed, costly edges orange, the planned lanes green over them, nodes as dots.
#pragma once

#include <QPointF>
#include <functional>
#include <optional>
#include <vector>

#include "edit/lane_edit.h"
#include "model/lane_graph.h"
#include "render/map_view.h"
#include "workbench/gap_tools.h"

namespace agrimap::workbench {

enum class LaneMode {
  kMove,
  kAddNode,
  kDeleteNode,
  kAddEdge,
  kDeleteEdge,
  kSplitEdge,
  kBlockEdge,
  kCostEdge,
  kStartGoal
};

struct LaneToolSettings {
  LaneMode mode = LaneMode::kMove;
  double cost_factor = 3.0;  // set by the cost mode, > 0
  double snap_radius = 0.5;  // [m] 0: no snapping
};

// What the tool picks from and the view draws: the edited graph and the planned lanes.
struct LaneScene {
  LaneGraph graph;
  std::vector<std::vector<Eigen::Vector2d>> lanes;  // map frame [m]
};

class LaneTool : public render::MapTool {
 public:
  // `snap`: the ridge point near a position (nullopt: none); may be empty.
  using Snap = std::function<std::optional<Eigen::Vector2d>(const Eigen::Vector2d&, double)>;
  LaneTool(const LaneToolSettings& s, const LaneScene& scene, EditSink sink, Snap snap);

  void press(render::MapView& v, QPointF map, Qt::KeyboardModifiers mods) override;
  void move(render::MapView& v, QPointF map, bool dragging) override;
  void release(render::MapView& v, QPointF map) override;
  void key(render::MapView& v, int key) override;
  void paint(QPainter& p, const render::MapView& v) const override;
  void reset();  // drops a half-made edge or start point (the mode changed)

  // The node within `pixels` of `map`, nearest first.
  std::optional<LaneNode> node_at(const render::MapView& v, QPointF map, double pixels = 8) const;
  // The end positions of the edge within `pixels` of `map`.
  std::optional<std::pair<Eigen::Vector2d, Eigen::Vector2d>> edge_at(const render::MapView& v,
                                                                     QPointF map,
                                                                     double pixels = 6) const;

 private:
  void edge_edit(const render::MapView& v, QPointF map);
  const LaneToolSettings& settings_;
  const LaneScene& scene_;
  EditSink sink_;
  Snap snap_;
  std::optional<LaneNode> dragged_;
  bool no_snap_ = false;                  // Shift at the press
  QPointF hover_;                         // [m]
  std::optional<Eigen::Vector2d> first_;  // add edge: the first node; start/goal: the start
};

void draw_lane_graph(QPainter& p, const render::MapView& v, const LaneScene& scene);

}  // namespace agrimap::workbench
