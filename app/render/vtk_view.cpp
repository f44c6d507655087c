// VtkView: layers, camera and the interactive point budget. The OpenGL plumbing lives in
// vtk_view_gl.cpp.
#include "render/vtk_view.h"

#include <QCoreApplication>
#include <QSurfaceFormat>

#include <vtkCamera.h>
#include <vtkCommand.h>
#include <vtkInteractorStyleTrackballCamera.h>

#include <QMouseEvent>
#include <QOpenGLContext>
#include <algorithm>
#include <cmath>

#include "render/cloud_layer.h"
#include "render/line_layers.h"
#include "render/point_budget.h"
#include "render/roi_widget.h"
#include "render/vtk_view_impl.h"

namespace agrimap::render {

void set_default_surface_format() {
  QSurfaceFormat f;
  f.setRenderableType(QSurfaceFormat::OpenGL);
  f.setVersion(3, 2);
  f.setProfile(QSurfaceFormat::CoreProfile);
  f.setSamples(0);
  f.setDepthBufferSize(24);
  f.setStencilBufferSize(8);
  f.setAlphaBufferSize(8);
  QSurfaceFormat::setDefaultFormat(f);
  QCoreApplication::setAttribute(Qt::AA_ShareOpenGLContexts);
}
namespace {

Rgb8 to_rgb8(const QColor& c) {
  return {static_cast<std::uint8_t>(c.red()), static_cast<std::uint8_t>(c.green()),
          static_cast<std::uint8_t>(c.blue())};
}

}  // namespace

VtkView::VtkView(QWidget* parent) : QOpenGLWidget(parent), d_(std::make_unique<Impl>()) {
  d_->window = vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New();
  d_->renderer = vtkSmartPointer<vtkRenderer>::New();
  d_->renderer->SetBackground(background_.redF(), background_.greenF(), background_.blueF());
  d_->renderer->SetBackgroundAlpha(1.0);  // opaque: Qt composes the widget with alpha
  d_->window->AddRenderer(d_->renderer);
  d_->overlay = vtkSmartPointer<vtkRenderer>::New();
  d_->overlay->SetLayer(1);
  d_->overlay->SetActiveCamera(d_->renderer->GetActiveCamera());
  d_->overlay->InteractiveOff();
  d_->window->SetNumberOfLayers(3);  // 0 the scene, 1 the overlay, 2 the axes marker
  d_->window->AddRenderer(d_->overlay);
  d_->interactor = vtkSmartPointer<vtkGenericRenderWindowInteractor>::New();
  d_->interactor->SetRenderWindow(d_->window);
  // The interactor must not render by itself (it would render outside paintGL, with no
  // framebuffer of ours bound); its render requests become update() instead.
  d_->interactor->EnableRenderOff();
  d_->interactor->AddObserver(vtkCommand::RenderEvent, this, &VtkView::request_frame);
  auto style = vtkSmartPointer<vtkInteractorStyleTrackballCamera>::New();
  d_->interactor->SetInteractorStyle(style);
  d_->bridge = std::make_unique<VtkEventBridge>(d_->interactor);
  d_->decor = std::make_unique<ViewDecor>(d_->renderer, d_->overlay, d_->interactor);
  roi_widget_ = std::make_unique<RoiWidget>(d_->interactor, d_->renderer,
                                            [this](const Roi& roi) { emit roi_edited(roi); });
  static const bool registered = [] {
    qRegisterMetaType<agrimap::Roi>();
    return true;
  }();
  (void)registered;

  setFocusPolicy(Qt::StrongFocus);
  setMinimumSize(320, 240);
  // paintGL overwrites every pixel (the blit), so Qt need not clear the framebuffer first:
  // one full-frame pass less per frame on software GL.
  setUpdateBehavior(QOpenGLWidget::PartialUpdate);
  settle_timer_.setSingleShot(true);
  settle_timer_.setInterval(settle_ms());
  connect(&settle_timer_, &QTimer::timeout, this, &VtkView::end_interaction);
  connect(this, &QOpenGLWidget::frameSwapped, this, [this] {
    if (!frame_pending_) return;
    frame_pending_ = false;
    const double ms = static_cast<double>(frame_clock_.nsecsElapsed()) * 1e-6;
    adapt_budget(ms);
    emit frame_rendered(ms);
  });
}

VtkView::~VtkView() {
  roi_widget_.reset();
  for (auto& [id, layer] : d_->layers) drop(std::move(layer));
  release_graphics();
  // ~QOpenGLWidget destroys the context after this object's members are gone.
  if (context()) disconnect(context(), nullptr, this, nullptr);
  d_->interactor->RemoveAllObservers();
  d_->window->RemoveAllObservers();
}

void VtkView::add_layer(const std::string& id, std::unique_ptr<Layer> layer) {
  auto it = d_->layers.find(id);
  bool visible = true;
  if (it != d_->layers.end()) {
    visible = it->second->visible();
    layer->set_point_scale(it->second->point_scale());
    layer->set_point_size(d_->point_px);
    layer->carry_over(*it->second);
    drop(std::move(it->second));
  } else {
    d_->order.push_back(id);
  }
  layer->set_visible(visible);
  layer->set_interactive(interacting_);
  layer->attach(d_->on_top.count(id) ? d_->overlay : d_->renderer);
  d_->layers[id] = std::move(layer);
  apply_budget();
  if (!d_->camera_framed) reset_camera();
  update_decor();
  emit layers_changed();
  update();
}

void VtkView::drop(std::unique_ptr<Layer> layer) {
  // The layer's buffers belong to our context: free them while it is current.
  const bool switch_context = d_->gl_ready && QOpenGLContext::currentContext() != context();
  if (switch_context) makeCurrent();
  layer->detach(d_->renderer);
  layer->detach(d_->overlay);
  layer.reset();
  if (switch_context) doneCurrent();
}

void VtkView::set_cloud_layer(const std::string& id, std::shared_ptr<const agrimap::Cloud> cloud,
                              ColorMode mode, QColor solid, std::shared_ptr<const PointColours> rgb,
                              std::shared_ptr<const PointColours> classes) {
  add_layer(id, std::make_unique<CloudLayer>(std::move(cloud), mode, to_rgb8(solid), d_->point_px,
                                             std::move(rgb), std::move(classes)));
}

void VtkView::set_cloud_layer(const std::string& id,
                              std::shared_ptr<const agrimap::PointCloudFrame> frame,
                              ColorMode mode) {
  if (!frame) return;
  // Shares the frame's colours (aliasing pointer: the frame stays alive with them).
  std::shared_ptr<const PointColours> rgb;
  if (frame->has_rgb()) rgb = std::shared_ptr<const PointColours>(frame, &frame->rgb);
  std::shared_ptr<const PointColours> classes;
  if (frame->cloud && !frame->labels.empty() && frame->labels.size() == frame->cloud->size()) {
    classes = std::make_shared<const PointColours>(class_colours(frame->labels));
  }
  auto layer = std::make_unique<CloudLayer>(frame->cloud, mode, to_rgb8(QColor(230, 230, 230)),
                                            d_->point_px, std::move(rgb), std::move(classes));
  layer->set_source(frame);
  add_layer(id, std::move(layer));
}

void VtkView::set_polyline_layer(const std::string& id, const std::vector<Eigen::Vector3d>& points,
                                 QColor colour, float width_px) {
  const double rgb[3] = {colour.redF(), colour.greenF(), colour.blueF()};
  add_layer(id, std::make_unique<PolylineLayer>(points, rgb, width_px));
}

void VtkView::set_box_layer(const std::string& id, const agrimap::Roi& roi, QColor colour) {
  const double rgb[3] = {colour.redF(), colour.greenF(), colour.blueF()};
  add_layer(id, std::make_unique<BoxLayer>(roi, rgb, 1.5f));
}

void VtkView::set_layer_color_mode(const std::string& id, ColorMode mode) {
  auto it = d_->layers.find(id);
  if (it == d_->layers.end() || !it->second->set_color_mode(mode)) return;
  update_decor();
  update();
}

std::optional<ColorMode> VtkView::layer_color_mode(const std::string& id) const {
  auto it = d_->layers.find(id);
  return it == d_->layers.end() ? std::nullopt : it->second->color_mode();
}

bool VtkView::layer_has_classes(const std::string& id) const {
  auto it = d_->layers.find(id);
  return it != d_->layers.end() && it->second->has_classes();
}

namespace {

CloudLayer* cloud_layer_of(std::map<std::string, std::unique_ptr<Layer>>& layers,
                           const std::string& id) {
  auto it = layers.find(id);
  return it == layers.end() ? nullptr : dynamic_cast<CloudLayer*>(it->second.get());
}

}  // namespace

bool VtkView::set_layer_color_field(const std::string& id, const std::string& name) {
  CloudLayer* layer = cloud_layer_of(d_->layers, id);
  if (!layer || !layer->set_color_field(name)) return false;
  update_decor();
  update();
  return true;
}

std::string VtkView::layer_color_field(const std::string& id) const {
  const CloudLayer* layer = cloud_layer_of(d_->layers, id);
  return layer && layer->color_mode() == ColorMode::kField ? layer->color_field() : std::string();
}

std::vector<std::string> VtkView::layer_fields(const std::string& id) const {
  const CloudLayer* layer = cloud_layer_of(d_->layers, id);
  return layer ? layer->field_names() : std::vector<std::string>{};
}

bool VtkView::set_layer_hidden_classes(const std::string& id, std::vector<std::uint8_t> hidden) {
  CloudLayer* layer = cloud_layer_of(d_->layers, id);
  if (!layer || !layer->set_hidden_classes(std::move(hidden))) return false;
  apply_budget();
  update_decor();
  update();
  return true;
}

std::vector<std::uint8_t> VtkView::layer_hidden_classes(const std::string& id) const {
  const CloudLayer* layer = cloud_layer_of(d_->layers, id);
  return layer ? layer->hidden_classes() : std::vector<std::uint8_t>{};
}

std::vector<std::pair<std::uint8_t, std::size_t>> VtkView::layer_class_counts(
    const std::string& id) const {
  const CloudLayer* layer = cloud_layer_of(d_->layers, id);
  return layer ? layer->class_counts() : std::vector<std::pair<std::uint8_t, std::size_t>>{};
}

bool VtkView::layer_has_rgb(const std::string& id) const {
  auto it = d_->layers.find(id);
  return it != d_->layers.end() && it->second->has_rgb();
}

void VtkView::set_layer_visible(const std::string& id, bool visible) {
  auto it = d_->layers.find(id);
  if (it == d_->layers.end() || it->second->visible() == visible) return;
  it->second->set_visible(visible);
  apply_budget();  // hidden layers give their share of the budget to the others
  update_decor();
  emit layers_changed();
  update();
}

bool VtkView::layer_visible(const std::string& id) const {
  auto it = d_->layers.find(id);
  return it != d_->layers.end() && it->second->visible();
}

void VtkView::remove_layer(const std::string& id) {
  auto it = d_->layers.find(id);
  if (it == d_->layers.end()) return;
  drop(std::move(it->second));
  d_->layers.erase(it);
  d_->on_top.erase(id);
  d_->order.erase(std::find(d_->order.begin(), d_->order.end(), id));
  apply_budget();
  update_decor();
  emit layers_changed();
  update();
}

bool VtkView::has_layer(const std::string& id) const { return d_->layers.count(id) != 0; }

std::vector<std::string> VtkView::layer_ids() const { return d_->order; }

bool VtkView::scene_bounds(double all[6]) const {
  bool any = false;
  for (const auto& [id, layer] : d_->layers) {
    double b[6];
    if (!layer->visible() || !layer->frames_camera() || !layer->bounds(b)) continue;
    for (int i = 0; i < 3; ++i) {
      all[2 * i] = any ? std::min(all[2 * i], b[2 * i]) : b[2 * i];
      all[2 * i + 1] = any ? std::max(all[2 * i + 1], b[2 * i + 1]) : b[2 * i + 1];
    }
    any = true;
  }
  return any;
}

void VtkView::orbit_camera(double degrees) {
  begin_interaction();
  vtkCamera* cam = d_->renderer->GetActiveCamera();
  cam->Azimuth(degrees);
  cam->OrthogonalizeViewUp();
  settle_timer_.start();
  update();
}

void VtkView::show_roi_widget(const agrimap::Roi& roi, const double limits[6]) {
  roi_widget_->show(roi, limits);
  update();
}

void VtkView::hide_roi_widget() {
  roi_widget_->hide();
  update();
}

bool VtkView::roi_widget_visible() const { return roi_widget_->visible(); }

std::optional<QPointF> VtkView::roi_face_on_screen(int face) const {
  const auto c = roi_widget_->face_centre(face);
  if (!c) return std::nullopt;
  vtkRenderer* r = d_->renderer;
  r->SetWorldPoint((*c)[0], (*c)[1], (*c)[2], 1.0);
  r->WorldToDisplay();
  double display[3];
  r->GetDisplayPoint(display);
  const double dpr = devicePixelRatioF();
  return QPointF(display[0] / dpr, height() - display[1] / dpr);
}

void VtkView::set_point_budget(std::size_t points) {
  budget_ = points;
  adapted_ = 0;
  points_per_ms_ = 0;
  apply_budget();
  update();
}

void VtkView::set_adaptive_budget(bool on) {
  adaptive_ = on;
  adapted_ = 0;
  points_per_ms_ = 0;
  apply_budget();
  update();
}

std::size_t VtkView::budget_in_use() const {
  return adaptive_ && adapted_ > 0 ? std::min(adapted_, budget_) : budget_;
}

void VtkView::adapt_budget(double frame_ms) {
  if (!adaptive_ || !frame_interactive_ || drawn_points_ == 0 || frame_ms <= 0) return;
  const double rate = static_cast<double>(drawn_points_) / frame_ms;
  // Smoothed, so that one slow frame (another process took the CPU) does not halve it.
  points_per_ms_ = points_per_ms_ > 0 ? 0.6 * points_per_ms_ + 0.4 * rate : rate;
  const auto want = static_cast<std::size_t>(points_per_ms_ * frame_target_ms());
  const std::size_t next = std::clamp(want, std::min(kMinBudget, budget_), budget_);
  const std::size_t now = budget_in_use();
  // Re-cut the subsets only on a real change: each cut uploads a new vertex buffer.
  if (next * 5 < now * 4 || next * 4 > now * 5) {
    adapted_ = next;
    apply_budget();
  }
}

std::size_t VtkView::total_points() const {
  std::size_t n = 0;
  for (const auto& [id, layer] : d_->layers) n += layer->visible() ? layer->point_count() : 0;
  return n;
}

void VtkView::apply_budget() {
  std::vector<Layer*> clouds;
  std::vector<std::size_t> counts;
  for (auto& [id, layer] : d_->layers) {
    if (layer->point_count() == 0 || !layer->visible()) continue;
    clouds.push_back(layer.get());
    counts.push_back(layer->point_count());
  }
  const auto shares = allocate_budget(counts, budget_in_use());
  for (std::size_t i = 0; i < clouds.size(); ++i) clouds[i]->set_budget(shares[i]);
}

void VtkView::request_frame() { update(); }

void VtkView::begin_interaction() {
  settle_timer_.stop();
  if (interacting_) return;
  interacting_ = true;
  for (auto& [id, layer] : d_->layers) layer->set_interactive(true);
}

void VtkView::end_interaction() {
  if (buttons_down_) return;  // a drag paused longer than settle_ms(): still interacting
  interacting_ = false;
  for (auto& [id, layer] : d_->layers) layer->set_interactive(false);
  update();
}

bool VtkView::event(QEvent* e) {
  switch (e->type()) {
    case QEvent::MouseButtonPress:
      press_px_ = static_cast<QMouseEvent*>(e)->position();
      [[fallthrough]];
    case QEvent::MouseButtonDblClick:
      buttons_down_ = true;
      begin_interaction();
      break;
    case QEvent::Wheel:
      begin_interaction();
      settle_timer_.start();
      break;
    case QEvent::MouseButtonRelease: {
      auto* m = static_cast<QMouseEvent*>(e);
      buttons_down_ = m->buttons() != Qt::NoButton;
      if (!buttons_down_) settle_timer_.start();
      if (m->button() == Qt::LeftButton && (m->position() - press_px_).manhattanLength() < 4) {
        const QPointF at = m->position();
        const Qt::KeyboardModifiers mods = m->modifiers();
        // After VTK saw the release, so the camera style has finished with the button.
        QTimer::singleShot(0, this, [this, at, mods] { emit clicked(at, mods); });
      }
      break;
    }
    default:
      break;
  }
  const double dpr = devicePixelRatioF();
  const int height_px = static_cast<int>(std::lround(height() * dpr));
  if (d_->gl_ready && d_->bridge->forward(e, dpr, height_px)) {
    e->accept();
    // Enter/Leave and focus handling still belong to QWidget.
    if (e->type() == QEvent::Enter || e->type() == QEvent::Leave) QOpenGLWidget::event(e);
    return true;
  }
  return QOpenGLWidget::event(e);
}

}  // namespace agrimap::render
