#include "workbench/stream_layers.h"

#include <QColor>
#include <algorithm>
#include <cmath>

#include "model/laser_scan.h"
#include "model/odometry.h"
#include "model/transform_tree.h"
#include "render/vtk_view.h"

namespace agrimap::workbench {
namespace {

std::shared_ptr<const Cloud> scan_points(const LaserScan& scan) {
  auto out = std::make_shared<Cloud>();
  for (std::size_t i = 0; i < scan.size(); ++i) {
    if (!scan.valid(i)) continue;
    PointXYZIRT p{};
    const double a = scan.angle(i);
    p.x = static_cast<float>(scan.ranges[i] * std::cos(a));
    p.y = static_cast<float>(scan.ranges[i] * std::sin(a));
    p.intensity = i < scan.intensities.size() ? scan.intensities[i] : 0.f;
    out->push_back(p);
  }
  return out;
}

// The message of `s` at or before `stamp` (the first when `stamp` is before them all).
std::size_t index_at(const io::Dataset& d, const io::StreamInfo& s, double stamp) {
  std::size_t lo = 0, hi = s.count;  // first index with a stamp > `stamp`
  while (lo < hi) {
    const std::size_t mid = (lo + hi) / 2;
    if (d.stamp(s.name, mid) <= stamp) {
      lo = mid + 1;
    } else {
      hi = mid;
    }
  }
  return lo == 0 ? 0 : lo - 1;
}

}  // namespace

std::shared_ptr<const PointCloudFrame> viewable_frame(const pipeline::Product& product,
                                                      bool* planar) {
  if (planar) *planar = false;
  if (auto pc = product.shared<PointCloudFrame>()) return pc;
  const LaserScan* scan = product.get<LaserScan>();
  if (!scan) return nullptr;
  if (planar) *planar = true;
  auto f = std::make_shared<PointCloudFrame>();
  f->stamp = scan->stamp;
  f->frame_id = scan->frame_id;
  f->cloud = scan_points(*scan);
  f->fields = {"x", "y", "z", "intensity"};
  return f;
}

StreamLayers::StreamLayers(render::VtkView& view, QObject* parent) : QObject(parent), view_(view) {}

void StreamLayers::set_dataset(std::shared_ptr<io::Dataset> dataset) {
  for (const auto& name : shown_) {
    view_.remove_layer("stream " + name);
    view_.remove_layer("path " + name);
  }
  shown_.clear();
  for (const auto& name : imu_shown_) emit imu_series(QString::fromStdString(name), {});
  imu_shown_.clear();
  dataset_ = std::move(dataset);
}

std::optional<io::StreamInfo> StreamLayers::info(const std::string& name) const {
  if (!dataset_) return std::nullopt;
  for (const auto& s : dataset_->streams()) {
    if (s.name == name) return s;
  }
  return std::nullopt;
}

QString StreamLayers::set_shown(const std::string& name, bool on) {
  const auto s = info(name);
  if (!s) return tr("no stream %1 in the open file").arg(QString::fromStdString(name));
  if (s->type == "Imu") return show_imu(*s, on);
  if (!on) {
    shown_.erase(name);
    view_.remove_layer("stream " + name);
    view_.remove_layer("path " + name);
    return {};
  }
  if (!s->readable || s->count == 0) {
    return tr("%1 (%2) cannot be shown: agrimap has no decoder for it or it is empty")
        .arg(QString::fromStdString(name), QString::fromStdString(s->type));
  }
  if (s->type != "PointCloud2" && s->type != "LaserScan" && s->type != "Odometry" &&
      s->type != "TF") {
    return tr("%1 is a %2 stream: clouds, laser scans, odometry and TF paths and IMU plots are "
              "shown")
        .arg(QString::fromStdString(name), QString::fromStdString(s->type));
  }
  if (s->type == "TF") {
    const QString problem = draw_tf_path(*s);
    if (!problem.isEmpty()) return problem;
    shown_.insert(name);
    return {};
  }
  shown_.insert(name);
  draw(*s);
  return {};
}

QString StreamLayers::show_imu(const io::StreamInfo& s, bool on) {
  const QString name = QString::fromStdString(s.name);
  if (!on) {
    imu_shown_.erase(s.name);
    emit imu_series(name, {});
    return {};
  }
  ImuSeries series;
  pipeline::Context ctx;
  for (std::size_t i = 0; i < s.count; ++i) {
    auto product = dataset_->read(s.name, i, ctx);
    const Imu* imu = product.ok() ? product->get<Imu>() : nullptr;
    if (!imu) continue;  // a damaged message: the plot skips it
    series.t.push_back(imu->stamp);
    series.yaw_rate.push_back(imu->angular_velocity.z() * 180.0 / M_PI);
    series.accel.push_back(imu->linear_acceleration.norm());
  }
  if (series.t.empty()) return tr("%1: no IMU message could be read").arg(name);
  imu_shown_.insert(s.name);
  emit imu_series(name, series);
  return {};
}

std::optional<double> StreamLayers::drawn_stamp(const std::string& name) const {
  auto it = drawn_stamp_.find(name);
  if (it == drawn_stamp_.end() || !shown(name)) return std::nullopt;
  return it->second;
}

void StreamLayers::set_cursor(double stamp) {
  cursor_ = stamp;
  for (const auto& name : shown_) {
    if (const auto s = info(name); s && s->type != "Odometry" && s->type != "TF") draw(*s);
  }
}

QString StreamLayers::draw_tf_path(const io::StreamInfo& s) {
  pipeline::Context ctx;
  auto product = dataset_->read(s.name, 0, ctx);  // a TF stream reads as the whole tree
  if (!product.ok()) return QString::fromStdString(product.error());
  const TransformTree* tree = product->get<TransformTree>();
  if (!tree) return tr("%1: no transforms").arg(QString::fromStdString(s.name));
  // REP 105: the robot's body frame in the fixed frame the recording has.
  auto first_of = [tree](std::initializer_list<const char*> names) -> std::string {
    for (const char* n : names) {
      if (tree->has_frame(n)) return n;
    }
    return {};
  };
  const std::string fixed = first_of({"map", "odom", "world"});
  const std::string body = first_of({"base_link", "base_footprint"});
  if (fixed.empty() || body.empty()) {
    return tr("%1: a path needs a map, odom or world frame and a base_link or base_footprint "
              "frame; the transforms name %2")
        .arg(QString::fromStdString(s.name), QString::fromStdString([&] {
               std::string all;
               for (const auto& f : tree->frames()) all += (all.empty() ? "" : ", ") + f;
               return all;
             }()));
  }
  std::vector<Eigen::Vector3d> path;
  constexpr int kSamples = 1000;  // evenly over the stream's span
  for (int i = 0; i <= kSamples; ++i) {
    const double t = s.first_stamp + (s.last_stamp - s.first_stamp) * i / kSamples;
    if (auto T = tree->lookup(fixed, body, t, 0.5); T.ok()) path.push_back(T->translation());
  }
  if (path.size() < 2) {
    return tr("%1: %2 -> %3 could not be looked up over the recording")
        .arg(QString::fromStdString(s.name), QString::fromStdString(fixed),
             QString::fromStdString(body));
  }
  view_.set_polyline_layer("path " + s.name, path, QColor(255, 170, 40), 2.5f);
  return {};
}

void StreamLayers::draw(const io::StreamInfo& s) {
  pipeline::Context ctx;
  if (s.type == "Odometry") {
    std::vector<Eigen::Vector3d> path;
    path.reserve(s.count);
    for (std::size_t i = 0; i < s.count; ++i) {
      auto product = dataset_->read(s.name, i, ctx);
      if (!product.ok()) continue;  // a damaged message: the path skips it
      if (const Odometry* o = product->get<Odometry>()) path.push_back(o->position);
    }
    view_.set_polyline_layer("path " + s.name, path, QColor(255, 170, 40), 2.5f);
    return;
  }
  const std::size_t index = index_at(*dataset_, s, cursor_);
  auto product = dataset_->read(s.name, index, ctx);
  if (!product.ok()) return;
  drawn_stamp_[s.name] = dataset_->stamp(s.name, index);
  bool planar = false;
  auto frame = viewable_frame(*product, &planar);
  if (!frame || !frame->cloud) return;
  const std::string id = "stream " + s.name;
  const auto mode = view_.layer_color_mode(id).value_or(
      planar ? render::ColorMode::kSolid : render::default_color_mode(*frame));
  view_.set_cloud_layer(id, frame, mode);
}

}  // namespace agrimap::workbench
