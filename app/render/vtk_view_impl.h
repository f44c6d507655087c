// Internal: the VTK side of VtkView, kept out of vtk_view.h so that users of the widget
// compile without VTK's headers.
#pragma once

#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>

#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "render/layer.h"
#include "render/view_decor.h"
#include "render/vtk_event_bridge.h"
#include "render/vtk_view.h"

namespace agrimap::render {

struct VtkView::Impl {
  vtkSmartPointer<vtkGenericOpenGLRenderWindow> window;
  vtkSmartPointer<vtkRenderer> renderer;
  // Layer 1 of the window, same camera, depth cleared: what is drawn here is never hidden
  // (the ghost over the map cloud it was made from).
  vtkSmartPointer<vtkRenderer> overlay;
  std::set<std::string> on_top;  // layers drawn by `overlay`
  vtkSmartPointer<vtkGenericRenderWindowInteractor> interactor;
  std::unique_ptr<VtkEventBridge> bridge;
  std::map<std::string, std::unique_ptr<Layer>> layers;
  std::vector<std::string> order;    // ids in the order they were first added
  bool camera_framed = false;        // reset_camera() ran once with something to frame
  bool gl_ready = false;             // initializeGL ran and the context is alive
  float point_px = 2.f;              // [device px] point size of cloud layers
  std::unique_ptr<ViewDecor> decor;  // ground grid, axes, legend
  std::string legend_layer;          // the layer whose legend is shown ("" : automatic)
};

}  // namespace agrimap::render
