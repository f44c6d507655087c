#include "recording.h"

#include <algorithm>

#include "io/atomic_file.h"

namespace agrimap::agrisim {
namespace {

class Exported : public agrimap::pipeline::Exportable {
 public:
  Exported(SimRecording r, agrimap::io::BagCompression c) : r_(std::move(r)), c_(c) {}
  agrimap::Expected<std::vector<std::string>> write(const std::string& dir,
                                                    agrimap::pipeline::Context&) const override {
    const std::string base = dir + "/";
    if (auto s = agrimap::io::write_ros1_bag(base + r_.bag_name, r_.bag, c_); !s.ok()) {
      return agrimap::Error{s.error()};
    }
    if (auto s = agrimap::write_tum(r_.truth, base + "ground_truth.tum"); !s.ok()) {
      return agrimap::Error{s.error()};
    }
    if (auto s =
            agrimap::io::write_file_atomically(base + "scene.json", r_.description.dump(2) + "\n");
        !s.ok()) {
      return agrimap::Error{s.error()};
    }
    return std::vector<std::string>{r_.bag_name, "ground_truth.tum", "scene.json"};
  }
  std::size_t bytes() const override {
    std::size_t b = sizeof(*this) + agrimap::product_bytes(r_.truth);
    for (const auto& [topic, clouds] : r_.bag.clouds) {
      for (const auto& f : clouds) b += agrimap::product_bytes(f);
    }
    for (const auto& [topic, scans] : r_.bag.scans) {
      for (const auto& s : scans) b += agrimap::product_bytes(s);
    }
    return b;
  }

 private:
  SimRecording r_;
  agrimap::io::BagCompression c_;
};

}  // namespace

Eigen::Isometry3d planar(double x, double y, double yaw, double z) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(x, y, z);
  return T;
}

void add_motion(const std::vector<TruthSample>& truth, const std::vector<OdomSample>& odom,
                double t0, double duration, SimRecording* rec) {
  for (const auto& s : truth) {
    if (s.stamp > duration) break;
    rec->truth.poses.push_back({t0 + s.stamp, planar(s.pose.x, s.pose.y, s.pose.yaw)});
  }
  auto& msgs = rec->bag.odometry["/odom"];
  for (const auto& o : odom) {
    if (o.stamp > duration) break;
    agrimap::Odometry m;
    m.stamp = t0 + o.stamp;
    m.position = Eigen::Vector3d(o.pose.x, o.pose.y, 0.0);
    m.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(o.pose.yaw, Eigen::Vector3d::UnitZ()));
    m.linear_velocity.x() = o.twist.v;
    m.angular_velocity.z() = o.twist.w;
    msgs.push_back(m);
    rec->bag.tf.push_back({m.stamp, "odom", "base_link", planar(o.pose.x, o.pose.y, o.pose.yaw)});
  }
}

SensorPoseFn sensor_on_path(const Path& path, double speed, double end, double height) {
  const float h = static_cast<float>(height);
  return [path, speed, end, h](double t) {
    const Pose2 p = path.at(std::min(t, end) * speed);
    Eigen::Isometry3f T = Eigen::Isometry3f::Identity();
    T.linear() = Eigen::AngleAxisf(static_cast<float>(p.yaw), Eigen::Vector3f::UnitZ()).matrix();
    T.translation() = Eigen::Vector3f(static_cast<float>(p.x), static_cast<float>(p.y), h);
    return T;
  };
}

agrimap::io::BagCompression bag_compression(Compression compression) {
  switch (compression) {
    case Compression::kLz4:
      return agrimap::io::BagCompression::kLz4;
    case Compression::kBz2:
      return agrimap::io::BagCompression::kBz2;
    case Compression::kNone:
      break;
  }
  return agrimap::io::BagCompression::kNone;
}

agrimap::pipeline::ExportablePtr make_exportable(SimRecording recording,
                                                 agrimap::io::BagCompression compression) {
  return std::make_shared<Exported>(std::move(recording), compression);
}

}  // namespace agrimap::agrisim
