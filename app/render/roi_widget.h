// Internal: the ROI as an interactive box (vtkBoxWidget2) whose six face handles can be
// dragged (rotation and scaling are off: the ROI is axis-aligned). The box shown is the ROI
// clipped to `limits`, since the default ROI spans kilometres; after a drag only the faces
// that moved change, so an unclipped face keeps its value.
#pragma once

#include <vtkSmartPointer.h>

#include <array>
#include <functional>
#include <optional>

#include "model/roi.h"

class vtkBoxWidget2;
class vtkBoxRepresentation;
class vtkRenderer;
class vtkRenderWindowInteractor;
class vtkObject;

namespace agrimap::render {

class RoiWidget {
 public:
  RoiWidget(vtkRenderWindowInteractor* interactor, vtkRenderer* renderer,
            std::function<void(const Roi&)> on_edited);
  ~RoiWidget();
  // Shows the box for `roi` clipped to `limits` (xmin xmax ymin ymax zmin zmax [m]).
  void show(const Roi& roi, const double limits[6]);
  void hide();
  bool visible() const { return visible_; }
  // The world position [m] of face handle `face` (0 -x, 1 +x, 2 -y, 3 +y, 4 -z, 5 +z).
  std::optional<std::array<double, 3>> face_centre(int face) const;
  // The box's current bounds as the widget draws them.
  void shown_bounds(double out[6]) const;

 private:
  void on_end_interaction(vtkObject*, unsigned long, void*);

  vtkSmartPointer<vtkBoxWidget2> widget_;
  vtkSmartPointer<vtkBoxRepresentation> rep_;
  std::function<void(const Roi&)> on_edited_;
  Roi roi_;
  double placed_[6] = {0, 0, 0, 0, 0, 0};  // bounds given to the widget
  bool visible_ = false;
};

}  // namespace agrimap::render
