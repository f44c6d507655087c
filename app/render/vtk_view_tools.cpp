// VtkView's reading aids: camera framing that fits both sides, the top-down view, the ground
// grid and legend (ViewDecor), and point picking with VTK's point picker.
#include <vtkCamera.h>
#include <vtkCoordinate.h>
#include <vtkPointPicker.h>
#include <vtkPropCollection.h>

#include "render/camera_fit.h"
#include "render/cloud_layer.h"
#include "render/vtk_view.h"
#include "render/vtk_view_impl.h"

namespace agrimap::render {
namespace {

void place(vtkRenderer* renderer, const CameraFit& fit, const double bounds[6]) {
  vtkCamera* cam = renderer->GetActiveCamera();
  cam->SetFocalPoint(fit.focal.data());
  cam->SetPosition(fit.position.data());
  cam->SetViewUp(fit.up.data());
  renderer->ResetCameraClippingRange(bounds);
}

double aspect_of(const QWidget& w) {
  return w.height() > 0 ? static_cast<double>(w.width()) / w.height() : 1.0;
}

}  // namespace

void VtkView::reset_camera() {
  double all[6];
  if (!scene_bounds(all)) return;
  // Oblique view from the south (-y), 40 deg above the horizon, z up: the usual way to
  // look at a field or a street scan.
  const double elev = 40.0 * M_PI / 180.0;
  vtkCamera* cam = d_->renderer->GetActiveCamera();
  const CameraFit fit = fit_box(all, {0, std::cos(elev), -std::sin(elev)}, {0, 0, 1},
                                cam->GetViewAngle(), aspect_of(*this));
  place(d_->renderer, fit, all);
  d_->decor->fit_grid(all);
  d_->camera_framed = true;
  update();
}

void VtkView::view_top_down() {
  double all[6];
  if (!scene_bounds(all)) return;
  vtkCamera* cam = d_->renderer->GetActiveCamera();
  place(d_->renderer, fit_box(all, {0, 0, -1}, {0, 1, 0}, cam->GetViewAngle(), aspect_of(*this)),
        all);
  d_->camera_framed = true;
  update();
}

void VtkView::set_layer_point_scale(const std::string& id, float scale, bool on_top) {
  auto it = d_->layers.find(id);
  if (it == d_->layers.end()) return;
  it->second->set_point_scale(scale);
  if (on_top != (d_->on_top.count(id) != 0)) {
    if (on_top) {
      d_->on_top.insert(id);
      it->second->move(d_->renderer, d_->overlay);
    } else {
      d_->on_top.erase(id);
      it->second->move(d_->overlay, d_->renderer);
    }
  }
  it->second->set_point_size(d_->point_px);
  update();
}

void VtkView::set_ground_grid_visible(bool on) {
  d_->decor->set_grid_visible(on);
  update();
}

bool VtkView::ground_grid_visible() const { return d_->decor->grid_visible(); }
double VtkView::ground_grid_step() const { return d_->decor->grid_step(); }

void VtkView::set_legend_layer(const std::string& id) {
  d_->legend_layer = id;
  update_decor();
  update();
}

std::string VtkView::legend_text() const { return d_->decor->legend_text(); }

void VtkView::update_decor() {
  double all[6];
  if (scene_bounds(all)) d_->decor->grow_grid(all);
  const Layer* chosen = nullptr;
  auto it = d_->layers.find(d_->legend_layer);
  if (it != d_->layers.end() && it->second->visible()) chosen = it->second.get();
  for (auto id = d_->order.rbegin(); !chosen && id != d_->order.rend(); ++id) {
    const Layer& l = *d_->layers.at(*id);
    if (l.visible() && l.point_count() > 0 && l.legend()) chosen = &l;
  }
  d_->decor->set_legend(chosen ? chosen->legend() : std::nullopt);
}

std::optional<VtkView::PointPick> VtkView::pick_point(QPointF px) {
  if (!d_->gl_ready) return std::nullopt;
  auto picker = vtkSmartPointer<vtkPointPicker>::New();
  picker->SetTolerance(0.006);  // of the window diagonal: ~10 px on a 1600 x 1000 view
  picker->PickFromListOn();
  std::vector<vtkProp*> props;
  for (const auto& [id, layer] : d_->layers) layer->pickable_props(props);
  if (props.empty()) return std::nullopt;
  for (vtkProp* p : props) picker->AddPickList(p);
  const double dpr = devicePixelRatioF();
  const double x = px.x() * dpr, y = (height() - px.y()) * dpr;
  if (!picker->Pick(x, y, 0, d_->renderer)) return std::nullopt;
  for (const auto& [id, layer] : d_->layers) {
    const auto index = layer->picked_index(picker->GetActor(), picker->GetPointId());
    if (!index) continue;
    const auto* cloud_layer = static_cast<const CloudLayer*>(layer.get());
    const PointXYZIRT& p = (*cloud_layer->cloud())[*index];
    return PointPick{id, *index, Eigen::Vector3d(p.x, p.y, p.z), cloud_layer->cloud(),
                     cloud_layer->source()};
  }
  return std::nullopt;
}

std::optional<QPointF> VtkView::world_to_widget(const Eigen::Vector3d& p) const {
  auto c = vtkSmartPointer<vtkCoordinate>::New();
  c->SetCoordinateSystemToWorld();
  c->SetValue(p.x(), p.y(), p.z());
  const double* d = c->GetComputedDoubleDisplayValue(d_->renderer);
  const double dpr = devicePixelRatioF();
  vtkCamera* cam = d_->renderer->GetActiveCamera();
  double f[3], e[3];
  cam->GetFocalPoint(f);
  cam->GetPosition(e);
  const Eigen::Vector3d dir = Eigen::Vector3d(f[0] - e[0], f[1] - e[1], f[2] - e[2]);
  if (dir.dot(p - Eigen::Vector3d(e[0], e[1], e[2])) <= 0) return std::nullopt;
  return QPointF(d[0] / dpr, height() - d[1] / dpr);
}

}  // namespace agrimap::render
