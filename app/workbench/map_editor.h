// The 2D map tab: the MapView with the session's occupancy grid, trajectory and submap
// outlines, and the gap tool (brush, line, close row gaps) on a tool bar above it. Edits go
// through a core edit::EditStack, driven by a QUndoStack so that Ctrl+Z / Ctrl+Shift+Z undo
// and redo them; after every run the edits are applied again to the new products
// (EditStack::rebase), and those that no longer apply are logged. The lane-graph tool
// (lane_tool.h, map_editor_lanes.cpp) edits a LaneGraph product the same way; after each of
// its edits the lanes are re-planned (in the EditStack) and redrawn.
#pragma once

#include <QWidget>
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "edit/edit_stack.h"
#include "model/expected.h"
#include "pipeline/product.h"
#include "workbench/gap_tools.h"
#include "workbench/lane_tool.h"
#include "workbench/loop_tool.h"

class QActionGroup;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QUndoStack;

namespace agrimap::render {
class MapView;
}

namespace agrimap::workbench {

class MapEditor : public QWidget {
  Q_OBJECT

 public:
  enum class Tool { kPan, kBrush, kLine, kRowGaps, kLanes, kLoops };

  explicit MapEditor(QWidget* parent = nullptr);
  ~MapEditor() override;

  // The session's latest products; `shown` are the pipeline's results (see SessionSnapshot).
  // `finished`: the run is complete, so edits that do not apply are logged (mid-run, the
  // final map does not exist yet and saying so every frame would bury the log).
  void show_products(const pipeline::ProductMap& products, const std::vector<std::string>& shown,
                     bool finished = true);
  // Replaces every edit (a project was opened or a new one started); clears undo history.
  void set_edits(const std::vector<edit::Edit>& edits);
  std::vector<edit::Edit> edits() const { return stack_.edits(); }
  // The products with the edits in effect applied: what an export writes.
  pipeline::ProductMap edited_products() const;
  // Applies an edit as if drawn (through the undo stack); the error says why it was refused.
  Status add_edit(edit::Edit e);

  void set_tool(Tool tool);
  ToolSettings& settings() { return settings_; }
  std::string product() const { return product_; }  // the grid edited
  render::MapView* view() const { return view_; }
  QUndoStack* undo_stack() const { return undo_; }
  RowGapTool* row_tool() const { return row_.get(); }
  LaneToolSettings& lane_settings() { return lane_settings_; }
  LaneTool* lane_tool() const { return lane_tool_.get(); }
  const LaneScene& lane_scene() const { return lane_scene_; }  // what the map draws
  std::string lane_product() const { return lane_product_; }   // the lane graph edited
  void set_lane_mode(LaneMode mode);
  LoopTool* loop_tool() const { return loop_tool_.get(); }
  std::string loop_product() const { return loop_product_; }  // the pose graph corrected

 signals:
  void edits_changed();
  void log(int level, QString source, QString message);  // level: pipeline::LogLevel

 private:
  void build_tool_bar();
  void on_edit_drawn(edit::EditOp op);
  void refresh();  // the view from the stack
  void choose_product(const std::vector<std::string>& shown);
  void build_lane_bar();
  void refresh_lanes();  // lane_scene_ from the stack
  void choose_lane_product();
  std::optional<Eigen::Vector2d> snap(const Eigen::Vector2d& p, double radius) const;
  void build_loop_bar();
  void choose_loop_product();  // the PoseGraph2D product of the latest run

  edit::EditStack stack_;
  QUndoStack* undo_;
  ToolSettings settings_;
  std::unique_ptr<BrushTool> brush_;
  std::unique_ptr<LineTool> line_;
  std::unique_ptr<RowGapTool> row_;
  LaneToolSettings lane_settings_;
  LaneScene lane_scene_;
  std::unique_ptr<LaneTool> lane_tool_;
  std::string lane_product_;  // LaneGraph product being edited ("" none)
  QComboBox* lane_mode_box_ = nullptr;
  std::unique_ptr<LoopTool> loop_tool_;
  std::string loop_product_;  // PoseGraph2D product corrected ("" none)
  QLabel* loop_status_ = nullptr;
  render::MapView* view_;
  QComboBox* product_box_;
  QComboBox* value_box_;
  QDoubleSpinBox* radius_box_;
  QDoubleSpinBox* gap_box_;
  QActionGroup* tools_;
  std::string product_;       // grid product being edited ("" none)
  bool auto_product_ = true;  // product_ follows the pipeline's results (not chosen by hand)
  std::map<std::string, std::uint64_t> keys_;  // grid/trajectory -> key at the last rebase
  std::vector<edit::EditOutcome> outcomes_;    // of the last rebase
  pipeline::ProductMap latest_;                // the session's newest products
  bool reported_ = false;                      // outcomes_ were logged
};

}  // namespace agrimap::workbench
