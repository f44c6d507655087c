// Internal: one named thing drawn by VtkView (a cloud, a polyline, a box). Holds its VTK
// actors; the view decides visibility and, for clouds, the interactive point budget.
#pragma once

#include <vtkActor.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>

#include <cstddef>
#include <optional>
#include <vector>

#include "render/cloud_colors.h"

namespace agrimap::render {

// What the colour legend shows for a cloud layer: the mode it is really drawn in, the value
// range of a ramp, the classes present for kClass (ascending codes).
struct LegendSpec {
  ColorMode mode = ColorMode::kSolid;
  ValueRange range;
  std::vector<std::uint8_t> classes;  // kClass: the classes drawn
  // kField: its title ("gps_time [s]") and a note ("since 350000000"), and for a categorical
  // or constant field the values drawn (ascending, at most 13: more are summarised).
  std::string title, note;
  std::vector<float> values;
};

class Layer {
 public:
  virtual ~Layer() = default;

  void attach(vtkRenderer* renderer) {
    for (auto& a : actors_) renderer->AddActor(a);
  }
  // Removes the actors and frees their GPU buffers in `renderer`'s window; the view makes
  // its context current first (freeing them later, under another context, would delete that
  // context's buffers).
  void detach(vtkRenderer* renderer) {
    for (auto& a : actors_) {
      if (renderer->GetRenderWindow()) a->ReleaseGraphicsResources(renderer->GetRenderWindow());
      renderer->RemoveActor(a);
    }
  }
  // Moves the actors to another renderer of the same window (their GPU buffers stay valid).
  void move(vtkRenderer* from, vtkRenderer* to) {
    for (auto& a : actors_) {
      from->RemoveActor(a);
      to->AddActor(a);
    }
  }
  void set_visible(bool visible) {
    visible_ = visible;
    apply_visibility();
  }
  bool visible() const { return visible_; }

  // Points that count against the interactive budget (0 for lines and boxes).
  virtual std::size_t point_count() const { return 0; }
  // Number of points to draw while the camera moves; at most point_count().
  virtual void set_budget(std::size_t /*points*/) {}
  // true: draw the budgeted subset; false: draw everything.
  virtual void set_interactive(bool /*on*/) {}
  // Points the layer draws in its current mode (0 when hidden).
  virtual std::size_t drawn_points() const { return 0; }
  // [device px] size of drawn points, for layers that draw points (times point_scale()).
  virtual void set_point_size(float /*px*/) {}
  void set_point_scale(float scale) { point_scale_ = scale; }
  float point_scale() const { return point_scale_; }
  // Recolours a cloud layer; false for layers without per-point colours.
  virtual bool set_color_mode(ColorMode /*mode*/) { return false; }
  virtual std::optional<ColorMode> color_mode() const { return std::nullopt; }
  // Whether the layer has recorded per-point colours (ColorMode::kRgb can be chosen).
  virtual bool has_rgb() const { return false; }
  virtual bool has_classes() const { return false; }
  // The colour legend of the layer as drawn, or nullopt (lines, boxes, solid colour).
  virtual std::optional<LegendSpec> legend() const { return std::nullopt; }
  // Called on a new layer that replaces `old` under the same id, after the view moved its
  // visibility and point scale over: a cloud layer keeps the user's field and class filter.
  virtual void carry_over(const Layer& /*old*/) {}
  // Whether reset_camera() should frame this layer (a huge default ROI box should not).
  virtual bool frames_camera() const { return true; }
  // Axis-aligned bounds [m] in the view's world frame: xmin xmax ymin ymax zmin zmax; false
  // when empty.
  virtual bool bounds(double out[6]) const = 0;

 protected:
  virtual void apply_visibility() {
    for (auto& a : actors_) a->SetVisibility(visible_);
  }
  std::vector<vtkSmartPointer<vtkActor>> actors_;
  bool visible_ = true;
  float point_scale_ = 1.f;
};

}  // namespace agrimap::render
