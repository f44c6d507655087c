// The loop-closure tool on the 2D map view (issue 19), over a run's PoseGraph2D product
// (model/pose_graph_2d.h). The map shows every loop closure as a line from its node to the
// origin of its submap: automatic ones cyan, manual ones magenta, rejected ones grey and
// dashed, the score beside each.
//   click a closure line   reject it (a remove_constraint edit; Ctrl+Z brings it back)
//   click a pose           pick that scan: it is drawn orange where it is; drag it over the
//                          place it should match, Q / E turn it by 1 deg (with Shift 5 deg)
//   M (bar: Match)         the pipeline's own matcher refines the placement against the
//                          submap nearest to it that the scan is not part of; the match is
//                          drawn green with its score
//   Enter (bar: Accept)    an add_constraint edit: the placement is stored as the guess, and
//                          the re-run refines it again exactly as the preview did
//   Esc                    drops the pick
#pragma once

#include <QString>
#include <functional>
#include <memory>
#include <optional>

#include "model/pose_graph_2d.h"
#include "render/map_view.h"
#include "workbench/gap_tools.h"

namespace agrimap::workbench {

class LoopTool : public render::MapTool {
 public:
  using Status = std::function<void(const QString&)>;  // one line for the tool bar
  LoopTool(EditSink sink, Status status);

  // The graph drawn and picked from (null: none); a pick on another graph is dropped.
  void set_graph(std::shared_ptr<const PoseGraph2D> graph);
  const PoseGraph2D* graph() const { return graph_.get(); }

  void press(render::MapView& v, QPointF map, Qt::KeyboardModifiers mods) override;
  void move(render::MapView& v, QPointF map, bool dragging) override;
  void release(render::MapView& v, QPointF map) override;
  void key(render::MapView& v, int key) override;
  void paint(QPainter& p, const render::MapView& v) const override;

  // The same steps as the mouse and keys, for the tool bar and scripted tests.
  bool pick(int node);            // false: no such node
  void place(const Pose2& pose);  // the picked scan's pose in the map frame
  bool match();                   // false: nothing picked, no target or the matcher failed
  bool accept();                  // false: nothing matched; else the edit went to the sink
  bool reject(int link);          // an automatic closure; false: not one
  void reset();

  std::optional<int> picked() const { return picked_; }
  Pose2 placed() const { return placed_; }
  int target() const { return target_; }  // submap index, -1 none
  std::optional<ConstraintMatch> result() const { return result_; }

 private:
  int link_at(const render::MapView& v, QPointF map) const;
  int node_at(const render::MapView& v, QPointF map) const;
  void choose_target();
  void say(const QString& text) const {
    if (status_) status_(text);
  }

  EditSink sink_;
  Status status_;
  std::shared_ptr<const PoseGraph2D> graph_;
  std::optional<int> picked_;
  std::vector<Eigen::Vector2d> scan_;  // the picked node's points in its own frame
  Pose2 placed_;
  int target_ = -1;
  std::optional<ConstraintMatch> result_;
  std::optional<QPointF> drag_from_;
};

}  // namespace agrimap::workbench
