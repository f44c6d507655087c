// The gap tool's three modes on the 2D map view, each turning mouse input into one edit:
//   brush      press, drag, release: a stroke of the brush radius along the mouse path
//   line       press at one end, release at the other
//   row gaps   click the row polygon's corners; double-click or Enter closes it and fills
//              the row's gaps up to the set length (Esc drops the polygon)
// The settings (value, radius, max gap) are read when an edit is made.
#pragma once

#include <QPointF>
#include <QPolygonF>
#include <functional>
#include <vector>

#include "edit/grid_edit.h"
#include "render/map_view.h"

namespace agrimap::workbench {

struct ToolSettings {
  edit::CellValue value = edit::CellValue::kOccupied;
  double radius = 0.1;   // [m] brush and line
  double max_gap = 0.5;  // [m] row gaps
};

using EditSink = std::function<void(edit::EditOp)>;

// What the three modes share: the settings they read and where their edits go.
class GapTool : public render::MapTool {
 public:
  GapTool(const ToolSettings& s, EditSink sink) : settings_(s), sink_(std::move(sink)) {}

 protected:
  const ToolSettings& settings_;
  EditSink sink_;
};

class BrushTool : public GapTool {
 public:
  using GapTool::GapTool;
  void press(render::MapView& v, QPointF map, Qt::KeyboardModifiers mods) override;
  void move(render::MapView& v, QPointF map, bool dragging) override;
  void release(render::MapView& v, QPointF map) override;
  void paint(QPainter& p, const render::MapView& v) const override;

 private:
  std::vector<QPointF> points_;  // [m] the stroke being drawn
  QPointF hover_;
};

class LineTool : public GapTool {
 public:
  using GapTool::GapTool;
  void press(render::MapView& v, QPointF map, Qt::KeyboardModifiers mods) override;
  void move(render::MapView& v, QPointF map, bool dragging) override;
  void release(render::MapView& v, QPointF map) override;
  void paint(QPainter& p, const render::MapView& v) const override;

 private:
  bool active_ = false;
  QPointF from_, to_;  // [m]
};

class RowGapTool : public GapTool {
 public:
  using GapTool::GapTool;
  void press(render::MapView& v, QPointF map, Qt::KeyboardModifiers mods) override;
  void move(render::MapView& v, QPointF map, bool dragging) override;
  void release(render::MapView& v, QPointF map) override;
  void double_click(render::MapView& v, QPointF map) override;
  void key(render::MapView& v, int key) override;
  void paint(QPainter& p, const render::MapView& v) const override;
  std::size_t corners() const { return polygon_.size(); }

 private:
  void finish();
  QPolygonF polygon_;  // [m] corners clicked so far
  QPointF hover_;
};

// The colour a value is previewed in.
QColor preview_colour(edit::CellValue v);

}  // namespace agrimap::workbench
