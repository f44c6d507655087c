// The top-down 2D map view: an occupancy grid as an image (ROS map colours: free white,
// occupied black, unknown grey), a trajectory polyline, outlines of other grids (submaps),
// and whatever the current tool draws on top. Plain QPainter: a grid is one image, so a
// software-GL canvas would only add cost.
//
// Map frame: x right, y up [m]. Mouse: wheel zooms about the cursor, the middle button (or
// the left one when no tool is set) pans; a tool set with set_tool() gets the left button
// in map coordinates.
#pragma once

#include <QColor>
#include <QImage>
#include <QPointF>
#include <QPolygonF>
#include <QWidget>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "model/occupancy_grid.h"

namespace agrimap::render {

class MapView;

// A tool on the map view (gap brush, row polygon ...); implemented by the workbench.
class MapTool {
 public:
  virtual ~MapTool() = default;
  virtual void press(MapView& view, QPointF map, Qt::KeyboardModifiers mods) = 0;
  virtual void move(MapView& view, QPointF map, bool dragging) = 0;
  virtual void release(MapView& view, QPointF map) = 0;
  virtual void double_click(MapView& view, QPointF map) { (void)view, (void)map; }
  virtual void key(MapView& view, int key) { (void)view, (void)key; }
  // Draws the tool's preview; the painter maps map metres to pixels already.
  virtual void paint(QPainter& painter, const MapView& view) const = 0;
};

class MapView : public QWidget {
  Q_OBJECT

 public:
  explicit MapView(QWidget* parent = nullptr);

  // The grid shown as an image (nullptr: none). Keeps the view unless `fit` is set.
  void set_grid(std::shared_ptr<const OccupancyGrid> grid, bool fit = false);
  const OccupancyGrid* grid() const { return grid_.get(); }
  void set_trajectory(std::vector<QPointF> points_map);  // [m], map frame
  void set_outlines(std::vector<QPolygonF> outlines_map);
  // Points [m, map frame] drawn over everything as dots with a dark rim, `colour` inside:
  // the scan at the cursor at its matched pose (the ghosting check). Empty: none.
  void set_overlay_points(std::vector<QPointF> points_map, QColor colour);
  std::size_t overlay_point_count() const { return ghost_.size(); }
  void set_tool(MapTool* tool);  // not owned; nullptr: pan with the left button
  // Painted over the grid and the trajectory, under the tool, whatever the tool (the lane
  // graph); the painter is in map metres. Empty: none.
  void set_overlay(std::function<void(QPainter&, const MapView&)> overlay);
  MapTool* tool() const { return tool_; }
  void fit();  // the grid (else the trajectory, else the overlay points) fills the view

  // Pixels <-> map metres.
  QPointF to_map(QPointF widget) const;
  QPointF to_widget(QPointF map) const;
  double scale() const { return scale_; }  // [px/m]
  std::optional<QPointF> cursor_map() const { return cursor_; }

 signals:
  void cursor_moved(QPointF map);  // [m]
  void cursor_left();

 protected:
  void paintEvent(QPaintEvent* e) override;
  void mousePressEvent(QMouseEvent* e) override;
  void mouseMoveEvent(QMouseEvent* e) override;
  void mouseReleaseEvent(QMouseEvent* e) override;
  void mouseDoubleClickEvent(QMouseEvent* e) override;
  void wheelEvent(QWheelEvent* e) override;
  void keyPressEvent(QKeyEvent* e) override;
  void leaveEvent(QEvent* e) override;
  void resizeEvent(QResizeEvent* e) override;

 private:
  QTransform map_to_widget() const;
  void rebuild_image();

  std::shared_ptr<const OccupancyGrid> grid_;
  QImage image_;  // one pixel per cell, row 0 = cell row 0 (flipped when drawn)
  std::vector<QPointF> trajectory_;
  std::vector<QPolygonF> outlines_;
  std::function<void(QPainter&, const MapView&)> overlay_;
  std::vector<QPointF> ghost_;
  QColor ghost_colour_;
  MapTool* tool_ = nullptr;
  QPointF centre_{0, 0};    // map point at the widget's centre [m]
  double scale_ = 50.0;     // [px/m]
  bool fitted_ = false;     // fit() ran once with something to fit
  bool navigated_ = false;  // the user panned or zoomed since the last fit()
  std::optional<QPoint> pan_from_;
  bool tool_drag_ = false;
  std::optional<QPointF> cursor_;
};

// The outline of a grid in the map frame [m] (its four corners).
QPolygonF grid_outline(const GridGeometry& g);

}  // namespace agrimap::render
