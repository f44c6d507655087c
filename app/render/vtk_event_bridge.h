// Internal: translates Qt input events into VTK interactor events (what VTK's Qt5-only
// QVTKInteractorAdapter does), so VTK's interactor styles drive the camera.
#pragma once

class QEvent;
class vtkRenderWindowInteractor;

namespace agrimap::render {

class VtkEventBridge {
 public:
  explicit VtkEventBridge(vtkRenderWindowInteractor* interactor) : interactor_(interactor) {}
  // `dpr` is the widget's devicePixelRatio and `height_px` its height in device pixels:
  // VTK wants device pixels with the origin at the bottom left. Returns true when the event
  // was one VTK handles.
  bool forward(QEvent* event, double dpr, int height_px);

 private:
  void set_position(double x, double y, double dpr, int height_px);
  vtkRenderWindowInteractor* interactor_;
};

}  // namespace agrimap::render
