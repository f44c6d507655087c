#include "render/roi_widget.h"

#include <vtkBoxRepresentation.h>
#include <vtkBoxWidget2.h>
#include <vtkCommand.h>
#include <vtkPolyData.h>
#include <vtkProperty.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>

#include <algorithm>
#include <array>
#include <cmath>

namespace agrimap::render {

RoiWidget::RoiWidget(vtkRenderWindowInteractor* interactor, vtkRenderer* renderer,
                     std::function<void(const Roi&)> on_edited)
    : widget_(vtkSmartPointer<vtkBoxWidget2>::New()),
      rep_(vtkSmartPointer<vtkBoxRepresentation>::New()),
      on_edited_(std::move(on_edited)) {
  rep_->SetPlaceFactor(1.0);  // the box exactly at the bounds it is given (default 0.5)
  rep_->SetHandleSize(6.0);   // [px]-ish: VTK scales it by the window size
  rep_->GetOutlineProperty()->SetColor(1.0, 0.85, 0.2);
  rep_->GetOutlineProperty()->SetLineWidth(2.0);
  rep_->GetSelectedOutlineProperty()->SetColor(1.0, 1.0, 0.5);
  rep_->GetHandleProperty()->SetColor(1.0, 0.6, 0.1);
  rep_->GetSelectedHandleProperty()->SetColor(1.0, 1.0, 0.3);
  rep_->GetFaceProperty()->SetOpacity(0.0);
  rep_->SetInsideOut(false);
  widget_->SetInteractor(interactor);
  widget_->SetDefaultRenderer(renderer);
  widget_->SetCurrentRenderer(renderer);
  widget_->SetRepresentation(rep_);
  widget_->SetRotationEnabled(false);     // the ROI is axis-aligned
  widget_->SetScalingEnabled(false);      // uniform scaling would move every face at once
  widget_->SetTranslationEnabled(false);  // a click inside the box turns the camera
  widget_->SetMoveFacesEnabled(true);
  widget_->AddObserver(vtkCommand::EndInteractionEvent, this, &RoiWidget::on_end_interaction);
}

RoiWidget::~RoiWidget() {
  widget_->RemoveAllObservers();
  widget_->Off();
}

void RoiWidget::show(const Roi& roi, const double limits[6]) {
  roi_ = roi;
  const double box[6] = {roi.min_x, roi.max_x, roi.min_y, roi.max_y, roi.min_z, roi.max_z};
  for (int a = 0; a < 3; ++a) {
    double lo = std::max(box[2 * a], limits[2 * a]);
    double hi = std::min(box[2 * a + 1], limits[2 * a + 1]);
    if (!(hi > lo)) {  // the ROI misses the limits on this axis: show its own extent
      lo = box[2 * a];
      hi = box[2 * a + 1];
    }
    placed_[2 * a] = lo;
    placed_[2 * a + 1] = hi;
  }
  rep_->PlaceWidget(placed_);
  if (!visible_) widget_->On();
  visible_ = true;
}

void RoiWidget::hide() {
  if (visible_) widget_->Off();
  visible_ = false;
}

void RoiWidget::shown_bounds(double out[6]) const {
  double* b = rep_->GetBounds();
  std::copy(b, b + 6, out);
}

std::optional<std::array<double, 3>> RoiWidget::face_centre(int face) const {
  if (!visible_ || face < 0 || face > 5) return std::nullopt;
  double b[6];
  shown_bounds(b);
  std::array<double, 3> c{(b[0] + b[1]) / 2, (b[2] + b[3]) / 2, (b[4] + b[5]) / 2};
  c[static_cast<std::size_t>(face / 2)] = b[face];
  return c;
}

void RoiWidget::on_end_interaction(vtkObject*, unsigned long, void*) {
  double b[6];
  shown_bounds(b);
  Roi next = roi_;
  double* fields[6] = {&next.min_x, &next.max_x, &next.min_y,
                       &next.max_y, &next.min_z, &next.max_z};
  bool changed = false;
  for (int i = 0; i < 6; ++i) {
    // A face that did not move keeps the ROI's own value (it may lie outside the limits).
    const double tolerance = 1e-6 * std::max(1.0, std::abs(placed_[i]));
    if (std::abs(b[i] - placed_[i]) <= tolerance) continue;
    *fields[i] = b[i];
    changed = true;
  }
  if (!changed) return;
  roi_ = next;
  std::copy(b, b + 6, placed_);
  if (on_edited_) on_edited_(next);
}

}  // namespace agrimap::render
