// A 3D view of point clouds, polylines and boxes: VTK renders through a
// vtkGenericOpenGLRenderWindow into this Qt6 QOpenGLWidget's framebuffer (VTK's own Qt widget
// is built for Qt5 on Debian and cannot be linked). While the camera moves, cloud layers
// draw a random subset within a point budget; when it stops they draw in full.
#pragma once

#include <Eigen/Core>

#include <QColor>
#include <QElapsedTimer>
#include <QOpenGLWidget>
#include <QTimer>
#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "model/cloud.h"
#include "model/point_types.h"
#include "model/roi.h"
#include "render/cloud_colors.h"

class vtkObject;

namespace agrimap::render {

// The default OpenGL surface VTK needs (3.2 core, no multisampling: software GL draws about
// twice as fast without it) and shared contexts. Call before constructing QApplication.
void set_default_surface_format();

class Layer;
class RoiWidget;

class VtkView : public QOpenGLWidget {
  Q_OBJECT

 public:
  explicit VtkView(QWidget* parent = nullptr);
  ~VtkView() override;

  // Adds or replaces the cloud layer `id`. Points [m] are drawn in the cloud's own frame,
  // which the view treats as its world frame (z up). `solid` is the colour of kSolid.
  // `rgb`: one recorded colour per point for kRgb, or null; `classes` the same for kClass.
  void set_cloud_layer(const std::string& id, std::shared_ptr<const agrimap::Cloud> cloud,
                       ColorMode mode, QColor solid = QColor(230, 230, 230),
                       std::shared_ptr<const PointColours> rgb = nullptr,
                       std::shared_ptr<const PointColours> classes = nullptr);
  // The frame's cloud, with its recorded colours when it has them (PointCloudFrame::has_rgb)
  // and its classes (one label per point) for kClass.
  void set_cloud_layer(const std::string& id, std::shared_ptr<const agrimap::PointCloudFrame> frame,
                       ColorMode mode);
  // Adds or replaces a polyline layer (e.g. a trajectory): `points` [m], joined in order.
  void set_polyline_layer(const std::string& id, const std::vector<Eigen::Vector3d>& points,
                          QColor colour, float width_px = 2.f);
  // Adds or replaces a wireframe box layer showing the ROI's box [m] (range limits not drawn).
  void set_box_layer(const std::string& id, const agrimap::Roi& roi, QColor colour);
  // Recolours cloud layer `id`; ignored for other layers. nullopt: not a cloud layer.
  // kRgb is ignored for a layer without recorded colours.
  void set_layer_color_mode(const std::string& id, ColorMode mode);
  std::optional<ColorMode> layer_color_mode(const std::string& id) const;
  bool layer_has_rgb(const std::string& id) const;
  bool layer_has_classes(const std::string& id) const;
  // Colours cloud layer `id` by its source frame's field `name` (ColorMode::kField: LAS
  // returns, GPS time, extra bytes, plant_id ...); false when it has no such field.
  bool set_layer_color_field(const std::string& id, const std::string& name);
  std::string layer_color_field(const std::string& id) const;  // "" unless kField
  std::vector<std::string> layer_fields(const std::string& id) const;
  // Draws only the points of cloud layer `id` whose class is not in `hidden` (a layer that
  // replaces it keeps the filter); false for a layer without classes.
  bool set_layer_hidden_classes(const std::string& id, std::vector<std::uint8_t> hidden);
  std::vector<std::uint8_t> layer_hidden_classes(const std::string& id) const;
  // The classes of layer `id`'s points with their counts, ascending (empty: none).
  std::vector<std::pair<std::uint8_t, std::size_t>> layer_class_counts(const std::string& id) const;
  // Points of layer `id` drawn `scale` times the normal size and, with `on_top`, over
  // everything else (an overlay that must stand out: the ghost over the map it was made
  // from). A replaced layer keeps both.
  void set_layer_point_scale(const std::string& id, float scale, bool on_top = false);
  void set_layer_visible(const std::string& id, bool visible);
  bool layer_visible(const std::string& id) const;
  void remove_layer(const std::string& id);
  bool has_layer(const std::string& id) const;
  std::vector<std::string> layer_ids() const;  // in the order they were first added
  // Frames all visible cloud and polyline layers, looking down at them obliquely, z up;
  // both the width and the height of the view fit (a wide aerial tile is not cut).
  void reset_camera();
  // Looks straight down (x right, y up) at the whole scene.
  void view_top_down();
  // Bounds [m] of the visible layers reset_camera() frames: xmin xmax ymin ymax zmin zmax;
  // false when there is none.
  bool scene_bounds(double out[6]) const;
  // Turns the camera about the focal point by `degrees` as a mouse drag would: the point
  // budget applies until settle_ms() after the last call (benchmarks, tests).
  void orbit_camera(double degrees);

  // The ground grid under the scene (on by default) and its spacing [m] (0: none yet).
  void set_ground_grid_visible(bool on);
  bool ground_grid_visible() const;
  double ground_grid_step() const;
  // The colour legend follows layer `id` ("" : the last added visible cloud layer that is
  // coloured by a value or a class). legend_text() is what it shows (empty: hidden).
  void set_legend_layer(const std::string& id);
  std::string legend_text() const;

  // The point of a visible cloud layer under `widget_px` (within a few pixels), nearest the
  // eye: the layer, its index in the layer's cloud and the frame it came from (when the
  // layer was set from a frame).
  struct PointPick {
    std::string layer;
    std::size_t index = 0;
    Eigen::Vector3d position = Eigen::Vector3d::Zero();  // [m] in the view's world frame
    std::shared_ptr<const agrimap::Cloud> cloud;
    std::shared_ptr<const agrimap::PointCloudFrame> frame;  // may be null
  };
  std::optional<PointPick> pick_point(QPointF widget_px);
  // Where world point `p` [m] is on the widget [px], nullopt behind the eye.
  std::optional<QPointF> world_to_widget(const Eigen::Vector3d& p) const;

  // The ROI as a box whose faces can be dragged; shown clipped to `limits` [m] (xmin xmax
  // ymin ymax zmin zmax). After each drag roi_edited() gives the ROI with the moved faces.
  void show_roi_widget(const agrimap::Roi& roi, const double limits[6]);
  void hide_roi_widget();
  bool roi_widget_visible() const;
  // Where face `face` (0 -x, 1 +x, 2 -y, 3 +y, 4 -z, 5 +z) of the ROI box is [widget px].
  std::optional<QPointF> roi_face_on_screen(int face) const;

  // Most points all cloud layers together draw while the camera moves (default 300k).
  void set_point_budget(std::size_t points);
  std::size_t point_budget() const { return budget_; }
  // Adaptive budget (on by default): from the points drawn per millisecond in the last
  // interactive frames, the budget in use shrinks so that a frame takes about
  // frame_target_ms(), never below kMinBudget points nor above point_budget(). Software GL
  // on a loaded machine draws 10x fewer points per second than on an idle one.
  void set_adaptive_budget(bool on);
  static constexpr double frame_target_ms() { return 50.0; }  // [ms] of drawing per frame
  static constexpr std::size_t kMinBudget = 10000;
  std::size_t budget_in_use() const;
  // Points drawn in the last rendered frame, all layers together.
  std::size_t drawn_points() const { return drawn_points_; }
  // Points of all visible cloud layers, i.e. what a full frame draws.
  std::size_t total_points() const;
  // True while the budget applies: a button is down, or the wheel turned in the last
  // settle_ms().
  bool interacting() const { return interacting_; }
  // True when the last rendered frame drew every visible point (no budget applied).
  bool last_frame_full() const { return last_frame_full_; }
  static constexpr int settle_ms() { return 200; }  // [ms] of quiet before a full redraw
  QColor background() const { return background_; }

 signals:
  // After each frame reaches the screen: `ms` from the start of paintGL to frameSwapped.
  void frame_rendered(double ms);
  // A layer was added, removed or changed visibility.
  void layers_changed();
  // The user dragged a face of the ROI box.
  void roi_edited(agrimap::Roi roi);
  // A left click that did not move the camera (press and release within a few pixels).
  void clicked(QPointF widget_px, Qt::KeyboardModifiers modifiers);

 protected:
  void initializeGL() override;
  void resizeGL(int w, int h) override;
  void paintGL() override;
  bool event(QEvent* e) override;

 private:
  struct Impl;
  void request_frame();  // VTK's interactor asked for a render
  // VTK's render window asks whether the context is current / to make it current.
  void on_make_current(vtkObject*, unsigned long, void*);
  void on_is_current(vtkObject*, unsigned long, void* call_data);
  void begin_interaction();
  void end_interaction();
  void apply_budget();
  void add_layer(const std::string& id, std::unique_ptr<Layer> layer);
  void release_graphics();
  void drop(std::unique_ptr<Layer> layer);  // detaches and frees it under our context
  void update_decor();  // the grid grows with the scene, the legend follows its layer

  std::unique_ptr<Impl> d_;
  std::unique_ptr<RoiWidget> roi_widget_;
  void adapt_budget(double frame_ms);
  std::size_t budget_ = 300000;
  bool adaptive_ = true;
  std::size_t adapted_ = 0;         // budget the frame rate allows (0: not measured yet)
  double points_per_ms_ = 0;        // smoothed throughput of interactive frames
  bool frame_interactive_ = false;  // the frame being timed drew a budgeted subset
  std::size_t drawn_points_ = 0;
  bool interacting_ = false;
  bool buttons_down_ = false;
  bool last_frame_full_ = true;
  bool frame_pending_ = false;  // paintGL ran; frameSwapped will report its time
  QElapsedTimer frame_clock_;
  QPointF press_px_;  // where the left button went down (click detection)
  QTimer settle_timer_;
  QColor background_{24, 26, 31};
};

}  // namespace agrimap::render

Q_DECLARE_METATYPE(agrimap::Roi)
