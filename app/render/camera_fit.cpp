#include "render/camera_fit.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace agrimap::render {

CameraFit fit_box(const double b[6], const Eigen::Vector3d& direction, const Eigen::Vector3d& up,
                  double view_angle_deg, double aspect, double margin) {
  const Eigen::Vector3d f = direction.normalized();
  const Eigen::Vector3d u = (up - up.dot(f) * f).normalized();
  const Eigen::Vector3d r = f.cross(u);
  const Eigen::Vector3d c((b[0] + b[1]) / 2, (b[2] + b[3]) / 2, (b[4] + b[5]) / 2);
  const double tan_v = std::tan(view_angle_deg * M_PI / 360.0) * margin;
  const double tan_h = tan_v * std::max(aspect, 1e-3);
  // A corner q (relative to c) at depth d + q.f from the eye is inside the view when
  // |q.r| <= (d + q.f) tan_h and |q.u| <= (d + q.f) tan_v: the smallest such d over all
  // eight corners, and never inside the box.
  double d = 0;
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d q =
        Eigen::Vector3d(b[i & 1], b[2 + ((i >> 1) & 1)], b[4 + ((i >> 2) & 1)]) - c;
    const double depth = q.dot(f);
    d = std::max(
        {d, std::abs(q.dot(r)) / tan_h - depth, std::abs(q.dot(u)) / tan_v - depth, -depth + 1e-3});
  }
  if (d <= 0) d = 1.0;  // a point: any distance sees it
  return {c, c - d * f, u};
}

double nice_step(double extent, double cells) {
  if (!(extent > 0) || !std::isfinite(extent)) return 1.0;
  const double raw = extent / std::max(cells, 1.0);
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  const double m = raw / p;
  return (m < 1.5 ? 1.0 : m < 3.5 ? 2.0 : m < 7.5 ? 5.0 : 10.0) * p;
}

}  // namespace agrimap::render
