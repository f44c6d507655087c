// Internal: a polyline (e.g. a trajectory) and a wireframe box (e.g. an ROI), drawn as
// lines in a single colour, never budgeted.
#pragma once

#include <Eigen/Core>

#include <vector>

#include "model/roi.h"
#include "render/layer.h"

namespace agrimap::render {

class PolylineLayer : public Layer {
 public:
  // `points` [m] in the view's world frame, joined in order; colour components in [0, 1].
  PolylineLayer(const std::vector<Eigen::Vector3d>& points, const double rgb[3], float width_px);
  bool bounds(double out[6]) const override;

 private:
  bool empty_ = true;
};

class BoxLayer : public Layer {
 public:
  // The ROI's box edges; its range limits are not drawn. The box does not steer
  // reset_camera(): the default ROI spans kilometres.
  BoxLayer(const Roi& roi, const double rgb[3], float width_px);
  bool bounds(double out[6]) const override;
  bool frames_camera() const override { return false; }

 private:
  Roi roi_;
};

}  // namespace agrimap::render
