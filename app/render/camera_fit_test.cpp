#include "render/camera_fit.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

namespace agrimap::render {
namespace {

// Projects corner i of `b` for a camera at `fit` with vertical angle `deg` and aspect `a`:
// normalised image coordinates, |x| <= 1 and |y| <= 1 inside the view.
Eigen::Vector2d project(const CameraFit& fit, const double b[6], int i, double deg, double a) {
  const Eigen::Vector3d p(b[i & 1], b[2 + ((i >> 1) & 1)], b[4 + ((i >> 2) & 1)]);
  const Eigen::Vector3d f = (fit.focal - fit.position).normalized();
  const Eigen::Vector3d r = f.cross(fit.up);
  const Eigen::Vector3d q = p - fit.position;
  const double t = std::tan(deg * M_PI / 360.0);
  return {q.dot(r) / (q.dot(f) * t * a), q.dot(fit.up) / (q.dot(f) * t)};
}

TEST(CameraFit, AWideTileFitsBothSidesOfALandscapeView) {
  // A 900 m x 300 m aerial tile, 40 m of relief, seen obliquely from the south in 16:10.
  const double b[6] = {0, 900, 0, 300, 0, 40};
  const double e = 40 * M_PI / 180;
  const CameraFit fit = fit_box(b, {0, std::cos(e), -std::sin(e)}, {0, 0, 1}, 30, 1.6, 0.9);
  double widest = 0;
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector2d s = project(fit, b, i, 30, 1.6);
    EXPECT_LE(std::abs(s.x()), 0.9 + 1e-9) << "corner " << i;
    EXPECT_LE(std::abs(s.y()), 0.9 + 1e-9) << "corner " << i;
    widest = std::max(widest, std::max(std::abs(s.x()), std::abs(s.y())));
  }
  EXPECT_NEAR(widest, 0.9, 1e-6);  // tight: one corner touches the margin
}

TEST(CameraFit, TopDownSeesTheWholeFootprint) {
  const double b[6] = {-50, 50, -10, 10, 0, 5};
  const CameraFit fit = fit_box(b, {0, 0, -1}, {0, 1, 0}, 30, 1.0, 1.0);
  EXPECT_NEAR(fit.position.x(), 0, 1e-9);
  EXPECT_GT(fit.position.z(), 5);
  // The x half-width 50 m at the top face (z = 5) fills the square view exactly.
  EXPECT_NEAR(50 / ((fit.position.z() - 5) * std::tan(15 * M_PI / 180)), 1.0, 1e-9);
}

TEST(CameraFit, NiceStepsAreOneTwoFiveDecades) {
  EXPECT_DOUBLE_EQ(nice_step(100), 10);
  EXPECT_DOUBLE_EQ(nice_step(230), 20);
  EXPECT_DOUBLE_EQ(nice_step(45), 5);
  EXPECT_DOUBLE_EQ(nice_step(0.8), 0.1);
  EXPECT_DOUBLE_EQ(nice_step(0), 1);
  EXPECT_DOUBLE_EQ(nice_step(NAN), 1);
}

}  // namespace
}  // namespace agrimap::render
