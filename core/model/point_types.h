// The point type agrimap uses for sensor clouds: x y z [m], intensity, ring (laser index)
// and time [s] relative to the sweep start, as Velodyne and RoboSense drivers publish them.
#pragma once

#include <pcl/pcl_macros.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cstdint>

namespace agrimap {

struct EIGEN_ALIGN16 PointXYZIRT {
  PCL_ADD_POINT4D;
  float intensity;
  std::uint16_t ring;
  float time;  // [s] since the first point of the sweep
  PCL_MAKE_ALIGNED_OPERATOR_NEW
};

using Cloud = pcl::PointCloud<PointXYZIRT>;

}  // namespace agrimap

POINT_CLOUD_REGISTER_POINT_STRUCT(agrimap::PointXYZIRT,
                                  (float, x, x)(float, y, y)(float, z,
                                                             z)(float, intensity,
                                                                intensity)(std::uint16_t, ring,
                                                                           ring)(float, time, time))
