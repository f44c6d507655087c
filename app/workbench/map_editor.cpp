#include "workbench/map_editor.h"

#include <QAction>
#include <QActionGroup>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QToolBar>
#include <QUndoStack>
#include <QVBoxLayout>
#include <algorithm>
#include <set>

#include "edit/apply_edits.h"
#include "model/trajectory.h"
#include "pipeline/context.h"
#include "render/map_view.h"
#include "workbench/edit_command.h"

namespace agrimap::workbench {

namespace {
QString q(const std::string& s) { return QString::fromStdString(s); }
}  // namespace

MapEditor::MapEditor(QWidget* parent) : QWidget(parent), undo_(new QUndoStack(this)) {
  setObjectName("map_editor");
  const EditSink sink = [this](edit::EditOp op) { on_edit_drawn(std::move(op)); };
  brush_ = std::make_unique<BrushTool>(settings_, sink);
  line_ = std::make_unique<LineTool>(settings_, sink);
  row_ = std::make_unique<RowGapTool>(settings_, sink);
  lane_tool_ = std::make_unique<LaneTool>(
      lane_settings_, lane_scene_, sink,
      [this](const Eigen::Vector2d& p, double radius) { return snap(p, radius); });
  loop_tool_ = std::make_unique<LoopTool>(sink, [this](const QString& s) {
    if (loop_status_) loop_status_->setText(s);
  });
  view_ = new render::MapView;
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(0);
  build_tool_bar();
  build_lane_bar();
  build_loop_bar();
  layout->addWidget(view_, 1);
  view_->set_overlay(
      [this](QPainter& p, const render::MapView& v) { draw_lane_graph(p, v, lane_scene_); });
  set_tool(Tool::kPan);
}

MapEditor::~MapEditor() { view_->set_tool(nullptr); }

void MapEditor::build_tool_bar() {
  auto* bar = new QToolBar;
  layout()->addWidget(bar);
  bar->addWidget(new QLabel(tr("Grid:")));
  product_box_ = new QComboBox;
  product_box_->setToolTip(tr("The occupancy grid product that is shown and edited"));
  bar->addWidget(product_box_);
  connect(product_box_, &QComboBox::currentTextChanged, this, [this](const QString& name) {
    if (name.isEmpty() || name.toStdString() == product_) return;
    product_ = name.toStdString();
    auto_product_ = false;
    refresh();
  });
  bar->addSeparator();
  tools_ = new QActionGroup(this);
  const auto add_tool = [&](const QString& text, const QString& tip, Tool tool) {
    QAction* a = bar->addAction(text);
    a->setCheckable(true);
    a->setToolTip(tip);
    a->setData(static_cast<int>(tool));
    tools_->addAction(a);
    connect(a, &QAction::triggered, this, [this, tool] { set_tool(tool); });
  };
  add_tool(tr("Pan"), tr("Drag to move the map; the wheel zooms"), Tool::kPan);
  add_tool(tr("Brush"), tr("Paint cells along the mouse path"), Tool::kBrush);
  add_tool(tr("Line"), tr("Press at one end, release at the other"), Tool::kLine);
  add_tool(tr("Row gaps"),
           tr("Click the corners of a crop row; double-click or Enter fills its gaps up to "
              "the maximum length"),
           Tool::kRowGaps);
  bar->addAction(tr("Fit"), view_, &render::MapView::fit)->setToolTip(tr("Show the whole grid"));
  // The tool settings on a second row, so that neither row overflows a narrow window.
  bar = new QToolBar;
  layout()->addWidget(bar);
  value_box_ = new QComboBox;
  value_box_->addItem(tr("Occupied"), static_cast<int>(edit::CellValue::kOccupied));
  value_box_->addItem(tr("Free"), static_cast<int>(edit::CellValue::kFree));
  value_box_->addItem(tr("Unknown"), static_cast<int>(edit::CellValue::kUnknown));
  value_box_->setToolTip(tr("What the brush and the line mark the cells as"));
  bar->addWidget(value_box_);
  connect(value_box_, &QComboBox::currentIndexChanged, this, [this] {
    settings_.value = static_cast<edit::CellValue>(value_box_->currentData().toInt());
  });
  const auto spin = [&](const QString& label, const QString& tip, double value, double max) {
    bar->addWidget(new QLabel(label));
    auto* s = new QDoubleSpinBox;
    s->setRange(0.0, max);
    s->setDecimals(2);
    s->setSingleStep(0.05);
    s->setSuffix(tr(" m"));
    s->setValue(value);
    s->setToolTip(tip);
    bar->addWidget(s);
    return s;
  };
  radius_box_ = spin(tr("Radius"), tr("Brush and line radius [m]"), settings_.radius, 10.0);
  connect(radius_box_, &QDoubleSpinBox::valueChanged, this, [this](double v) {
    settings_.radius = v;
    view_->update();
  });
  gap_box_ = spin(tr("Max gap"), tr("Longest gap along a row that is closed [m]"),
                  settings_.max_gap, 100.0);
  gap_box_->setMinimum(0.01);
  connect(gap_box_, &QDoubleSpinBox::valueChanged, this,
          [this](double v) { settings_.max_gap = v; });
  bar->addSeparator();
  // Short fixed labels here (the Edit menu's actions name the edit they undo).
  QAction* undo = bar->addAction(tr("Undo"), undo_, &QUndoStack::undo);
  QAction* redo = bar->addAction(tr("Redo"), undo_, &QUndoStack::redo);
  undo->setEnabled(false);
  redo->setEnabled(false);
  connect(undo_, &QUndoStack::canUndoChanged, undo, &QAction::setEnabled);
  connect(undo_, &QUndoStack::canRedoChanged, redo, &QAction::setEnabled);
  connect(undo_, &QUndoStack::undoTextChanged, undo,
          [undo](const QString& text) { undo->setToolTip(tr("Undo %1").arg(text)); });
  connect(undo_, &QUndoStack::redoTextChanged, redo,
          [redo](const QString& text) { redo->setToolTip(tr("Redo %1").arg(text)); });
}

void MapEditor::set_tool(Tool tool) {
  for (QAction* a : tools_->actions()) {
    a->setChecked(a->data().toInt() == static_cast<int>(tool));
  }
  switch (tool) {
    case Tool::kPan:
      view_->set_tool(nullptr);
      break;
    case Tool::kBrush:
      view_->set_tool(brush_.get());
      break;
    case Tool::kLine:
      view_->set_tool(line_.get());
      break;
    case Tool::kRowGaps:
      view_->set_tool(row_.get());
      break;
    case Tool::kLanes:
      lane_tool_->reset();
      view_->set_tool(lane_tool_.get());
      break;
    case Tool::kLoops:
      loop_tool_->reset();
      view_->set_tool(loop_tool_.get());
      break;
  }
  view_->update();
}

void MapEditor::on_edit_drawn(edit::EditOp op) {
  if (std::holds_alternative<PoseConstraintEdit>(op)) {
    if (Status s = add_edit({loop_product_, std::move(op)}); !s.ok()) {
      emit log(static_cast<int>(pipeline::LogLevel::kWarning), "map", q(s.error()));
    }
    return;
  }
  const bool lane = std::holds_alternative<edit::LaneEdit>(op);
  if (lane && lane_product_.empty()) {
    emit log(static_cast<int>(pipeline::LogLevel::kWarning), "map",
             tr("no lane graph to edit: run a pipeline that makes one"));
    return;
  }
  if (!lane && product_.empty()) {
    emit log(static_cast<int>(pipeline::LogLevel::kWarning), "map",
             tr("no occupancy grid to edit: run a pipeline that makes one"));
    return;
  }
  if (Status s = add_edit({lane ? lane_product_ : product_, std::move(op)}); !s.ok()) {
    emit log(static_cast<int>(pipeline::LogLevel::kWarning), "map", q(s.error()));
  }
}

Status MapEditor::add_edit(edit::Edit e) {
  const edit::Edit copy = e;
  auto applied = stack_.push(std::move(e));
  if (!applied.ok()) return Error{applied.error()};
  QString message = q(edit::outcome_message(*applied));
  if (const edit::LanePlan* plan = stack_.lane_plan(copy.product)) {
    message +=
        tr("; %1 lanes re-planned in %2 ms").arg(plan->routes.size()).arg(plan->plan_ms, 0, 'f', 1);
    for (const auto& w : plan->warnings) {
      emit log(static_cast<int>(pipeline::LogLevel::kWarning), "map", q(w));
    }
  }
  emit log(static_cast<int>(pipeline::LogLevel::kInfo), "map", message);
  undo_->push(new EditCommand(stack_, copy, [this] {
    refresh();
    emit edits_changed();
  }));
  return {};
}

void MapEditor::set_edits(const std::vector<edit::Edit>& edits) {
  undo_->clear();
  const auto outcomes = stack_.reset(edits);
  if (!stack_.base().empty()) {
    for (const auto& o : outcomes) {
      if (!o.applied) {
        emit log(static_cast<int>(pipeline::LogLevel::kWarning), "map",
                 q(edit::outcome_message(o)));
      }
    }
  }
  refresh();
  emit edits_changed();
}

void MapEditor::show_products(const pipeline::ProductMap& products,
                              const std::vector<std::string>& shown, bool finished) {
  std::map<std::string, std::uint64_t> keys;
  for (const auto& [name, p] : products) {
    if (p.get<OccupancyGrid>() || p.get<Trajectory>() || p.get<LaneGraph>() ||
        p.get<PoseGraph2D>()) {
      keys[name] = p.key();
    }
  }
  latest_ = products;
  const bool same = keys == keys_ && !products.empty() && !stack_.base().empty();
  if (!same) {
    keys_ = keys;
    outcomes_ = stack_.rebase(products);
    reported_ = false;
    choose_product(shown);
    choose_lane_product();
    choose_loop_product();
    refresh();
  }
  if (finished && !reported_) {
    reported_ = true;
    for (const auto& o : outcomes_) {
      if (!o.applied) {
        emit log(static_cast<int>(pipeline::LogLevel::kWarning), "map",
                 q(edit::outcome_message(o)));
      }
    }
  }
}

void MapEditor::choose_product(const std::vector<std::string>& shown) {
  QStringList names;
  std::set<std::string> grids;
  for (const auto& [name, p] : stack_.base()) {
    if (p.get<OccupancyGrid>()) grids.insert(name), names << q(name);
  }
  std::string pick = product_;
  // Until the operator picks a grid, follow the pipeline's result (the per-frame submap
  // exists long before the final map does).
  if (auto_product_ || !grids.count(pick)) {
    pick.clear();
    for (const auto& s : shown) {
      if (grids.count(s)) {
        pick = s;
        break;
      }
    }
    if (pick.empty() && grids.count("map")) pick = "map";
    if (pick.empty() && !grids.empty()) pick = *grids.begin();
  }
  product_ = pick;
  const QSignalBlocker block(product_box_);
  product_box_->clear();
  product_box_->addItems(names);
  product_box_->setCurrentText(q(product_));
}

void MapEditor::refresh() {
  const pipeline::ProductMap& base = stack_.base();
  std::shared_ptr<const OccupancyGrid> grid;
  if (const OccupancyGrid* edited = stack_.grid(product_)) {
    grid = std::make_shared<const OccupancyGrid>(*edited);
  } else if (auto it = base.find(product_); it != base.end()) {
    grid = it->second.shared<OccupancyGrid>();
  }
  view_->set_grid(grid);
  std::vector<QPolygonF> outlines;
  std::vector<QPointF> path;
  for (const auto& [name, p] : base) {
    if (const auto* g = p.get<OccupancyGrid>(); g && name != product_ && g->width() > 0) {
      outlines.push_back(render::grid_outline(g->geometry));
    }
    if (const auto* t = p.get<Trajectory>(); t && path.empty()) {
      for (const auto& pose : t->poses) path.emplace_back(pose.position().x(), pose.position().y());
    }
  }
  view_->set_outlines(std::move(outlines));
  view_->set_trajectory(std::move(path));
  refresh_lanes();
}

pipeline::ProductMap MapEditor::edited_products() const {
  pipeline::ProductMap out = latest_;  // not the stack's base: other products move on
  (void)edit::apply_edits(out, stack_.edits());
  return out;
}

}  // namespace agrimap::workbench
