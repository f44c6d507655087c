#include "workbench/view_controller.h"

#include "workbench/stream_layers.h"

#include <QDir>
#include <QFileInfo>
#include <cmath>

#include "model/laser_scan.h"
#include "render/cloud_colors.h"
#include "render/vtk_view.h"
#include "workbench/layers_dock.h"
#include "workbench/pipeline_dock.h"
#include "workbench/session_worker.h"
#include "workbench/timeline.h"

namespace agrimap::workbench {
namespace {

constexpr int kRefreshEveryMs = 1000;  // [ms] map rebuilds during a run
// The scan at the cursor over the map: cyan, which no height, intensity or time ramp uses and
// which stands out on the dark low end of the height ramp (magenta did not).
const QColor kGhost(0, 235, 255);
const QColor kRawScan(235, 235, 235);  // a scan before any pose: as in the 3D view

QColor qcolour(render::Rgb8 c) { return QColor(c.r, c.g, c.b); }

// Occupied cells (p >= 0.5) of a grid as points at z = 0 in the grid's frame.
std::shared_ptr<const Cloud> occupied_cells(const OccupancyGrid& g, std::uint16_t label) {
  auto out = std::make_shared<Cloud>();
  for (int y = 0; y < g.height(); ++y) {
    for (int x = 0; x < g.width(); ++x) {
      if (g.at(x, y) < 50) continue;
      const Eigen::Vector2d c = g.geometry.cell_centre(x, y);
      PointXYZIRT p{};
      p.x = static_cast<float>(c.x());
      p.y = static_cast<float>(c.y());
      p.intensity = g.at(x, y);
      p.ring = label;
      out->push_back(p);
    }
  }
  return out;
}

std::vector<Eigen::Vector3d> positions(const Trajectory& t) {
  std::vector<Eigen::Vector3d> out;
  out.reserve(t.size());
  for (const auto& p : t.poses) out.push_back(p.position());
  return out;
}

}  // namespace

ViewController::ViewController(Parts parts, QObject* parent) : QObject(parent), p_(parts) {
  refresh_later_.setSingleShot(true);
  connect(&refresh_later_, &QTimer::timeout, this, &ViewController::refresh);
  connect(&p_.worker, &SessionWorker::opened, this, &ViewController::on_opened);
  connect(&p_.worker, &SessionWorker::frame_done, this, &ViewController::on_frame);
  connect(&p_.worker, &SessionWorker::stopped, this,
          [this](const SessionSnapshot& s, const SessionResult&) { on_stopped(s); });
  connect(&p_.worker, &SessionWorker::param_checked, this, [this] { show_roi(); });
  connect(&p_.timeline, &Timeline::cursor_moved, this, &ViewController::on_cursor);
  connect(&p_.view, &render::VtkView::roi_edited, this, &ViewController::on_roi_edited);
  connect(&p_.layers, &LayersDock::roi_editing_toggled, this, &ViewController::set_roi_editing);
  connect(&p_.inspector, &InspectorDock::submap_changed, this, &ViewController::show_submap);
  connect(&p_.inspector, &InspectorDock::ghosting_changed, this,
          &ViewController::show_cursor_frame);
  connect(&p_.inspector, &InspectorDock::keep_requested, this, &ViewController::keep);
  connect(&p_.inspector, &InspectorDock::shown_changed, this, &ViewController::show_ab);
  connect(&p_.inspector, &InspectorDock::reference_changed, this, &ViewController::load_reference);
  since_refresh_.start();
}

void ViewController::set_dataset(std::shared_ptr<io::Dataset> dataset) {
  dataset_ = std::move(dataset);
  raw_frame_ = -1;
  if (!dataset_) return;
  const QString truth =
      QFileInfo(QString::fromStdString(dataset_->path())).dir().filePath("ground_truth.tum");
  if (QFileInfo::exists(truth)) p_.inspector.set_reference_path(truth);
}

std::vector<double> ViewController::frame_stamps() const {
  std::vector<double> stamps;
  if (!dataset_ || !def_ || def_->inputs.empty()) return stamps;
  // The stream make_frame_source binds the first input to: the first of its type.
  for (const auto& s : dataset_->streams()) {
    if (s.type != def_->inputs.front().type || !s.readable) continue;
    stamps.reserve(s.count);
    for (std::size_t i = 0; i < s.count; ++i) stamps.push_back(dataset_->stamp(s.name, i));
    break;
  }
  return stamps;
}

void ViewController::on_opened(const QString& error) {
  def_ = error.isEmpty() ? p_.registry.find_pipeline(p_.pipeline.pipeline_id()) : nullptr;
  history_.set_pipeline(def_);
  optimised_.reset();
  map_.reset();
  for (const char* id : {"map_cloud", "frame", "submap"}) p_.view.remove_layer(id);
  p_.timeline.set_stamps(frame_stamps());
  p_.pipeline.set_cursor(p_.timeline.has_span() ? std::optional<double>(p_.timeline.cursor())
                                                : std::nullopt);
  // A freshly opened recording shows its first frame at once, before anything runs (a laser
  // scan as points); the pipeline's input type chooses the stream.
  raw_frame_ = -1;
  raw_scan_.reset();
  if (p_.timeline.has_span()) show_raw_frame(p_.timeline.frame());
  show_cursor_frame();  // no poses yet: the raw scan goes to the Map tab
  p_.inspector.set_submaps({});
  show_roi();
}

void ViewController::on_frame(const FrameRecord& r) {
  history_.add(r);
  p_.timeline.follow(r.stamp);
  if (p_.timeline.following()) p_.pipeline.set_cursor(r.stamp);
  if (since_refresh_.elapsed() >= kRefreshEveryMs) {
    refresh();
  } else if (!refresh_later_.isActive()) {
    refresh_later_.start(kRefreshEveryMs);
  }
}

void ViewController::on_stopped(const SessionSnapshot& s) {
  optimised_.reset();
  for (const auto& [name, product] : s.products) {
    if (auto t = product.shared<Trajectory>(); t && (!optimised_ || name == "trajectory")) {
      optimised_ = t;
    }
  }
  refresh_later_.stop();
  refresh();
}

void ViewController::refresh() {
  since_refresh_.restart();
  if (history_.has_poses()) {
    map_ = history_.map_cloud(optimised_.get(), kMapPoints);
    if (map_->empty()) {
      p_.view.remove_layer("map_cloud");
    } else {
      const auto mode = p_.view.layer_color_mode("map_cloud").value_or(render::ColorMode::kHeight);
      p_.view.set_cloud_layer("map_cloud", map_, mode);
    }
  }
  show_cursor_frame();
  p_.inspector.set_submaps(history_.submaps());
  show_submap();
  show_roi();
  emit refreshed();
}

void ViewController::on_cursor(double stamp, int frame) {
  p_.pipeline.set_cursor(stamp);
  const FrameView* f = history_.at_or_before(stamp);
  if (!f || static_cast<int>(f->index) != frame) show_raw_frame(frame);
  show_cursor_frame();
}

void ViewController::show_raw_frame(int frame) {
  if (!dataset_ || !def_ || def_->inputs.empty() || frame < 0 || frame == raw_frame_) return;
  for (const auto& s : dataset_->streams()) {
    if (s.type != def_->inputs.front().type || !s.readable) continue;
    pipeline::Context ctx;
    auto product = dataset_->read(s.name, static_cast<std::size_t>(frame), ctx);
    if (!product.ok()) return;
    bool planar = false;
    std::shared_ptr<const PointCloudFrame> pc = viewable_frame(*product, &planar);
    if (!pc || !pc->cloud) return;
    raw_frame_ = frame;
    raw_scan_ = planar ? pc->cloud : nullptr;
    // A scan is flat: by height it would be one colour, the darkest; a solid light one shows.
    const auto mode = p_.view.layer_color_mode("input").value_or(
        planar ? render::ColorMode::kSolid : render::default_color_mode(*pc));
    p_.view.set_cloud_layer("input", pc, mode);
    return;
  }
}

void ViewController::show_cursor_frame() {
  const FrameView* f =
      p_.timeline.has_span() ? history_.at_or_before(p_.timeline.cursor()) : history_.latest();
  p_.inspector.set_frame_images(f ? f->images : std::vector<FrameImage>{});
  if (!f || !p_.inspector.ghosting() || !history_.has_poses()) {
    p_.view.remove_layer("frame");
    // Before a run (no poses) the Map tab shows the laser scan at the cursor as it is, in
    // the scanner's frame, light grey: something to look at before anything ran.
    emit ghost_changed(history_.has_poses() ? nullptr : raw_scan_, kRawScan);
    p_.inspector.set_ghost_text(history_.has_poses()
                                    ? tr("No frame at the cursor has run yet.")
                                    : tr("The pipeline outputs no poses: nothing to overlay."));
    return;
  }
  auto cloud = history_.frame_in_map(*f, optimised_.get());
  if (!cloud) return;
  p_.view.set_cloud_layer("frame", cloud, render::ColorMode::kSolid, kGhost);
  p_.view.set_layer_point_scale("frame", 2.f, true);
  emit ghost_changed(cloud, kGhost);
  const Eigen::Isometry3d T = f->pose.value_or(Eigen::Isometry3d::Identity());
  const double yaw = std::atan2(T.rotation()(1, 0), T.rotation()(0, 0)) * 180.0 / M_PI;
  p_.inspector.set_ghost_text(tr("Frame %1 at %2 s: matched at x %3 m, y %4 m, yaw %5°; "
                                 "%6 points in cyan over the map.")
                                  .arg(f->index + 1)  // numbered from 1, as the timeline
                                  .arg(f->stamp - p_.timeline.start(), 0, 'f', 2)
                                  .arg(T.translation().x(), 0, 'f', 2)
                                  .arg(T.translation().y(), 0, 'f', 2)
                                  .arg(yaw, 0, 'f', 1)
                                  .arg(cloud->size()));
}

std::optional<std::string> ViewController::roi_key() const {
  if (!def_) return std::nullopt;
  for (const auto& spec : def_->params) {
    if (spec.type == pipeline::ParamType::kRoi) return spec.key;
  }
  return std::nullopt;
}

void ViewController::show_roi() {
  const auto key = roi_key();
  const auto& values = p_.pipeline.values();
  const auto it = key ? values.find(*key) : values.end();
  const Roi* roi = it != values.end() ? std::get_if<Roi>(&it->second) : nullptr;
  // A pipeline whose crop is switchable (cloud_preprocess's `crop_enabled`) and off crops
  // nothing: its box would only be stray lines around the data.
  const auto crop = values.find("crop_enabled");
  const bool* crop_on = crop != values.end() ? std::get_if<bool>(&crop->second) : nullptr;
  if (!roi || (crop_on && !*crop_on && !roi_editing_)) {
    p_.view.remove_layer("roi");
    p_.view.hide_roi_widget();
    return;
  }
  p_.view.set_box_layer("roi", *roi, QColor(255, 210, 60));
  double limits[6];
  if (!roi_editing_ || !p_.view.scene_bounds(limits)) {
    p_.view.hide_roi_widget();
    return;
  }
  // Room around the data to pull a face outwards.
  for (int a = 0; a < 3; ++a) {
    const double margin = 0.25 * std::max(1.0, limits[2 * a + 1] - limits[2 * a]);
    limits[2 * a] -= margin;
    limits[2 * a + 1] += margin;
  }
  p_.view.show_roi_widget(*roi, limits);
}

void ViewController::set_roi_editing(bool on) {
  roi_editing_ = on;
  show_roi();
}

void ViewController::on_roi_edited(const Roi& roi) {
  if (const auto key = roi_key()) p_.pipeline.edit_param(*key, roi);
}

void ViewController::show_submap() {
  const int index = p_.inspector.selected_submap();
  const bool alone = p_.inspector.submap_alone();
  if (p_.view.has_layer("map_cloud"))
    p_.view.set_layer_visible("map_cloud", !(alone && index >= 0));
  for (const auto& s : history_.submaps()) {
    if (s.index != index) continue;
    const auto label = static_cast<std::uint16_t>(s.index);
    p_.view.set_cloud_layer("submap", occupied_cells(*s.grid, label), render::ColorMode::kSolid,
                            qcolour(render::category_colour(label)));
    p_.view.set_layer_visible("submap", true);
    return;
  }
  p_.view.remove_layer("submap");
}

void ViewController::keep(bool as_b) {
  KeptRun run;
  run.pipeline_id = def_ ? def_->id : std::string();
  run.label = def_ ? def_->label : std::string();
  run.frames = history_.size();
  run.trajectory = optimised_;
  run.map_cloud = map_;
  (as_b ? b_ : a_) = std::move(run);
  update_figures();
}

const KeptRun* ViewController::kept(bool b) const {
  const auto& r = b ? b_ : a_;
  return r ? &*r : nullptr;
}

void ViewController::load_reference(const QString& path) {
  reference_.reset();
  reference_error_.clear();
  if (!path.isEmpty()) {
    auto t = read_tum(path.toStdString());
    if (t.ok()) {
      reference_ = std::make_shared<const Trajectory>(std::move(*t));
    } else {
      reference_error_ = QString::fromStdString(t.error());
    }
  }
  update_figures();
}

void ViewController::update_figures() {
  std::optional<RunFigures> fa, fb;
  for (bool b : {false, true}) {
    const KeptRun* run = kept(b);
    if (!run) continue;
    RunFigures f = compute_figures(*run, reference_.get());
    if (!reference_error_.isEmpty()) f.error = reference_error_.toStdString();
    (b ? fb : fa) = f;
  }
  p_.inspector.show_runs(kept(false), fa ? &*fa : nullptr, kept(true), fb ? &*fb : nullptr);
  show_ab();
}

void ViewController::show_ab() {
  const auto shown = p_.inspector.shown();
  const KeptRun* run = shown == InspectorDock::Shown::kA   ? kept(false)
                       : shown == InspectorDock::Shown::kB ? kept(true)
                                                           : nullptr;
  const bool live = run == nullptr;
  for (const char* id : {"map_cloud", "trajectory", "frame"}) {
    if (p_.view.has_layer(id)) p_.view.set_layer_visible(id, live);
  }
  if (live) {
    p_.view.remove_layer("ab_map");
    p_.view.remove_layer("ab_trajectory");
    return;
  }
  if (run->map_cloud && !run->map_cloud->empty()) {
    p_.view.set_cloud_layer("ab_map", run->map_cloud, render::ColorMode::kHeight);
  } else {
    p_.view.remove_layer("ab_map");
  }
  if (run->trajectory) {
    p_.view.set_polyline_layer(
        "ab_trajectory", positions(*run->trajectory),
        shown == InspectorDock::Shown::kA ? QColor(90, 200, 255) : QColor(255, 90, 200), 3.f);
  } else {
    p_.view.remove_layer("ab_trajectory");
  }
}

}  // namespace agrimap::workbench
