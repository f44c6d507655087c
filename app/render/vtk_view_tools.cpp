// VtkView's reading aids: camera framing that fits both sides, the top-down view, the ground
// grid and legend (ViewDecor), and point picking.
#include <vtkCamera.h>
#include <vtkCoordinate.h>
#include <vtkMatrix4x4.h>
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
  // The visible point nearest the click on screen (within kRadius px), the nearest to the eye
  // among equally near ones: what CloudCompare's picking does. Not vtkPointPicker: of the
  // points within its tolerance it keeps the first one closer to the eye, so on a gently
  // sloping field it returned the neighbour uphill of the point under the cursor.
  constexpr double kRadius = 6.0;  // [widget px]
  if (width() <= 0 || height() <= 0) return std::nullopt;
  vtkCamera* cam = d_->renderer->GetActiveCamera();
  vtkMatrix4x4* m = cam->GetCompositeProjectionTransformMatrix(aspect_of(*this), -1, 1);
  double e[16];
  for (int i = 0; i < 16; ++i) e[i] = m->GetElement(i / 4, i % 4);
  const double w = width(), h = height();
  double best_d2 = kRadius * kRadius, best_depth = 2.0;
  std::optional<PointPick> best;
  for (const auto& [id, layer] : d_->layers) {
    const auto* cloud_layer = dynamic_cast<const CloudLayer*>(layer.get());
    if (!cloud_layer || !layer->visible() || !cloud_layer->cloud()) continue;
    const Cloud& cloud = *cloud_layer->cloud();
    for (std::size_t i = 0; i < cloud.size(); ++i) {
      if (!cloud_layer->shows(i)) continue;  // a hidden class
      const PointXYZIRT& p = cloud[i];
      const double cw = e[12] * p.x + e[13] * p.y + e[14] * p.z + e[15];
      if (!(cw > 0)) continue;  // behind the eye (or not finite)
      const double sx = (1 + (e[0] * p.x + e[1] * p.y + e[2] * p.z + e[3]) / cw) / 2 * w;
      const double sy = (1 - (e[4] * p.x + e[5] * p.y + e[6] * p.z + e[7]) / cw) / 2 * h;
      const double d2 = (sx - px.x()) * (sx - px.x()) + (sy - px.y()) * (sy - px.y());
      const double depth = (e[8] * p.x + e[9] * p.y + e[10] * p.z + e[11]) / cw;
      if (depth < -1 || depth > 1) continue;  // clipped by the near or far plane
      if (d2 < best_d2 - 1e-9 || (d2 <= best_d2 + 1e-9 && depth < best_depth)) {
        best_d2 = d2;
        best_depth = depth;
        best = PointPick{id, i, Eigen::Vector3d(p.x, p.y, p.z), cloud_layer->cloud(),
                         cloud_layer->source()};
      }
    }
  }
  return best;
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
