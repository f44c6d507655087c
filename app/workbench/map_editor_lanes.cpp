// The Map tab's lane-graph part: the tool bar row of the lane tool, which LaneGraph product
// is edited, what the view draws (the edited graph and the re-planned lanes from the
// EditStack, else the run's own) and the snapping to the structure map's lane centre.
#include <QAction>
#include <QActionGroup>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QLayout>
#include <QToolBar>

#include "edit/lane_plan.h"
#include "edit/lane_snap.h"
#include "model/lane_route.h"
#include "render/map_view.h"
#include "workbench/map_editor.h"

namespace agrimap::workbench {

void MapEditor::build_lane_bar() {
  auto* bar = new QToolBar;
  bar->setObjectName("lane_bar");
  layout()->addWidget(bar);
  QAction* tool = bar->addAction(tr("Lanes"));
  tool->setCheckable(true);
  tool->setToolTip(tr("Edit the lane graph; the lanes are re-planned after every edit"));
  tool->setData(static_cast<int>(Tool::kLanes));
  tools_->addAction(tool);
  connect(tool, &QAction::triggered, this, [this] { set_tool(Tool::kLanes); });
  lane_mode_box_ = new QComboBox;
  lane_mode_box_->setObjectName("lane_mode");
  const std::pair<QString, LaneMode> modes[] = {
      {tr("Move node"), LaneMode::kMove},         {tr("Add node"), LaneMode::kAddNode},
      {tr("Delete node"), LaneMode::kDeleteNode}, {tr("Add edge"), LaneMode::kAddEdge},
      {tr("Delete edge"), LaneMode::kDeleteEdge}, {tr("Split edge"), LaneMode::kSplitEdge},
      {tr("Block edge"), LaneMode::kBlockEdge},   {tr("Edge cost"), LaneMode::kCostEdge},
      {tr("Start / goal"), LaneMode::kStartGoal}};
  for (const auto& [text, mode] : modes) lane_mode_box_->addItem(text, static_cast<int>(mode));
  lane_mode_box_->setToolTip(
      tr("Drag a node (it snaps to the lane centre unless Shift is held); click to add or "
         "delete a node; click two nodes for an edge; click an edge to delete, split, block "
         "or slow it; click a start and a goal for a lane"));
  bar->addWidget(lane_mode_box_);
  connect(lane_mode_box_, &QComboBox::currentIndexChanged, this,
          [this] { set_lane_mode(static_cast<LaneMode>(lane_mode_box_->currentData().toInt())); });
  bar->addWidget(new QLabel(tr("Cost")));
  auto* cost = new QDoubleSpinBox;
  cost->setRange(0.1, 100.0);
  cost->setDecimals(1);
  cost->setValue(lane_settings_.cost_factor);
  cost->setPrefix(tr("× "));
  cost->setToolTip(tr("The factor an edge's length is weighed with (a slow lane)"));
  bar->addWidget(cost);
  connect(cost, &QDoubleSpinBox::valueChanged, this,
          [this](double v) { lane_settings_.cost_factor = v; });
  bar->addWidget(new QLabel(tr("Snap")));
  auto* radius = new QDoubleSpinBox;
  radius->setRange(0.0, 5.0);
  radius->setDecimals(2);
  radius->setSingleStep(0.1);
  radius->setSuffix(tr(" m"));
  radius->setValue(lane_settings_.snap_radius);
  radius->setToolTip(tr("A moved node snaps to the lane centre within this radius [m]"));
  bar->addWidget(radius);
  connect(radius, &QDoubleSpinBox::valueChanged, this,
          [this](double v) { lane_settings_.snap_radius = v; });
}

void MapEditor::set_lane_mode(LaneMode mode) {
  lane_settings_.mode = mode;
  lane_tool_->reset();
  const int i = lane_mode_box_->findData(static_cast<int>(mode));
  if (i >= 0 && i != lane_mode_box_->currentIndex()) lane_mode_box_->setCurrentIndex(i);
  view_->update();
}

void MapEditor::choose_lane_product() {
  // The graph to route on, not the lanes planned on it.
  std::string pick;
  for (const auto& [name, p] : stack_.base()) {
    if (!p.get<LaneGraph>() || name == edit::kLanesProduct) continue;
    if (pick.empty() || name == lane_product_) pick = name;
  }
  lane_product_ = pick;
}

void MapEditor::refresh_lanes() {
  lane_scene_ = {};
  if (const edit::LanePlan* plan = stack_.lane_plan(lane_product_)) {
    lane_scene_.graph = plan->graph;
    for (const auto& r : plan->routes) lane_scene_.lanes.push_back(r.polyline);
  } else if (auto it = stack_.base().find(lane_product_); it != stack_.base().end()) {
    lane_scene_.graph = *it->second.get<LaneGraph>();
    if (auto l = stack_.base().find(edit::kLanesProduct); l != stack_.base().end()) {
      if (const auto* lanes = l->second.get<LaneGraph>()) {
        // The run's lanes: each chain's nodes in order.
        for (const auto& [start, goal] : lane_chain_ends(*lanes)) {
          auto route = plan_lane_route(*lanes, start, goal);
          if (route.ok()) lane_scene_.lanes.push_back(route->polyline);
        }
      }
    }
  }
  view_->update();
}

std::optional<Eigen::Vector2d> MapEditor::snap(const Eigen::Vector2d& p, double radius) const {
  const pipeline::ProductMap& base = stack_.base();
  auto it = base.find("structure_map");
  if (it == base.end()) it = base.find(product_);
  if (it == base.end() || !it->second.get<OccupancyGrid>()) return std::nullopt;
  return edit::snap_to_ridge(*it->second.get<OccupancyGrid>(), p, radius);
}

}  // namespace agrimap::workbench
