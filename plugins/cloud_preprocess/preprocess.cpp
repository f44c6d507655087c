// The only translation unit that instantiates PCL's filters for PointXYZIRT.
#define PCL_NO_PRECOMPILE
#include "preprocess.h"

#include <pcl/common/common.h>
#include <pcl/filters/statistical_outlier_removal.h>
#include <pcl/filters/voxel_grid.h>
#include <pcl/search/kdtree.h>

#include <cmath>
#include <limits>

namespace agrimap::preprocess {

Cloud crop_roi(const Cloud& in, const Roi& roi) {
  Cloud out;
  out.header = in.header;
  out.reserve(in.size());
  for (const auto& p : in.points) {
    if (roi.contains(p.x, p.y, p.z)) out.push_back(p);
  }
  return out;
}

Expected<Cloud> voxel_downsample(const Cloud& in, double leaf) {
  Cloud out;
  out.header = in.header;
  if (in.empty() || leaf <= 0.0) {
    out = in;
    return out;
  }
  PointXYZIRT lo, hi;
  pcl::getMinMax3D(in, lo, hi);
  const double nx = std::floor((hi.x - lo.x) / leaf) + 1;
  const double ny = std::floor((hi.y - lo.y) / leaf) + 1;
  const double nz = std::floor((hi.z - lo.z) / leaf) + 1;
  if (nx * ny * nz > static_cast<double>(std::numeric_limits<std::int32_t>::max())) {
    return Error{"voxel_size " + std::to_string(leaf) +
                 " m is too small for a cloud this large (voxel indices would overflow); "
                 "use a larger voxel or crop first"};
  }
  pcl::VoxelGrid<PointXYZIRT> grid;
  grid.setInputCloud(in.makeShared());
  const float l = static_cast<float>(leaf);
  grid.setLeafSize(l, l, l);
  grid.filter(out);
  return out;
}

Cloud remove_outliers(const Cloud& in, int k, double std_ratio) {
  Cloud out;
  out.header = in.header;
  if (in.size() <= static_cast<std::size_t>(k)) {
    out = in;  // too few points to estimate neighbourhood statistics
    return out;
  }
  pcl::StatisticalOutlierRemoval<PointXYZIRT> sor;
  sor.setInputCloud(in.makeShared());
  sor.setMeanK(k);
  sor.setStddevMulThresh(std_ratio);
  sor.filter(out);
  return out;
}

}  // namespace agrimap::preprocess
