// Internal: what the 3D view draws around the data so that a user can read it, as
// CloudCompare and RViz do: a ground grid under the scene with its spacing written in the
// corner, the axes of the world frame (bottom-left marker), and a colour legend of the
// cloud whose colours the user chose (a ramp with its range, or the classes present).
#pragma once

#include <vtkActor.h>
#include <vtkLegendBoxActor.h>
#include <vtkOrientationMarkerWidget.h>
#include <vtkPolyData.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkSmartPointer.h>
#include <vtkTextActor.h>

#include <optional>

#include "render/layer.h"

namespace agrimap::render {

class ViewDecor {
 public:
  // The grid goes into `renderer` (the scene), the texts and legends into `overlay` (drawn
  // after the scene and its overlay layers, so nothing covers them).
  ViewDecor(vtkRenderer* renderer, vtkRenderer* overlay, vtkRenderWindowInteractor* interactor);
  ~ViewDecor();
  // The axes marker needs the interactor's window: enabled once the GL context exists.
  void enable_axes();

  // A grid in the plane z = zmin of `bounds` [m] covering their x-y extent, about ten cells
  // across, lines on multiples of the spacing. Kept while new bounds lie inside it.
  void fit_grid(const double bounds[6]);
  void grow_grid(const double bounds[6]);  // refits only when `bounds` leave the grid
  void set_grid_visible(bool on);
  bool grid_visible() const { return grid_visible_; }
  double grid_step() const { return step_; }  // [m] 0 before the first fit

  // The legend of one layer (nullopt hides it).
  void set_legend(const std::optional<LegendSpec>& spec);
  bool legend_visible() const;
  // What the legend says, for tests: title and range, or the class names, one per line.
  std::string legend_text() const;

 private:
  void build_grid(const double bounds[6]);
  vtkRenderer* renderer_;
  vtkRenderer* overlay_;
  vtkRenderWindowInteractor* interactor_;
  vtkSmartPointer<vtkActor> grid_;
  vtkSmartPointer<vtkTextActor> grid_label_;
  vtkSmartPointer<vtkOrientationMarkerWidget> axes_;
  vtkSmartPointer<vtkScalarBarActor> ramp_;
  vtkSmartPointer<vtkTextActor> ramp_title_;  // above the bar (the bar's own overlaps it)
  vtkSmartPointer<vtkLegendBoxActor> classes_;
  vtkSmartPointer<vtkPolyData> swatch_;
  double extent_[4] = {0, 0, 0, 0};  // x-y extent the grid covers [m]
  double step_ = 0;
  bool grid_visible_ = true;
  std::string legend_text_;
};

}  // namespace agrimap::render
