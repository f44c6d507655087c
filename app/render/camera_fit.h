// Where a perspective camera must stand to see a whole box: the distance along its view
// direction from the box centre at which every corner falls inside the view. VTK's
// ResetCamera fits the bounding sphere to the vertical angle only, which leaves a wide
// aerial tile cut at both sides in a landscape window; this fits both angles.
#pragma once

#include <Eigen/Core>

namespace agrimap::render {

struct CameraFit {
  Eigen::Vector3d focal;     // [m] the box centre
  Eigen::Vector3d position;  // [m] the eye
  Eigen::Vector3d up;        // unit view-up
};

// `bounds` xmin xmax ymin ymax zmin zmax [m]; `direction` from eye to focal point and `up`
// need not be unit or exactly orthogonal (up is re-orthogonalised; it must not be parallel
// to direction). `view_angle_deg` is the vertical view angle, `aspect` width / height of the
// viewport; `margin` < 1 leaves a border (0.9: the box fills 90 % of the tighter side).
CameraFit fit_box(const double bounds[6], const Eigen::Vector3d& direction,
                  const Eigen::Vector3d& up, double view_angle_deg, double aspect,
                  double margin = 0.9);

// A 1, 2 or 5 times 10^k step [m] such that `extent` spans about `cells` of them: the
// spacing of the ground grid.
double nice_step(double extent, double cells = 10.0);

}  // namespace agrimap::render
