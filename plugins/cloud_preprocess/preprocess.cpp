// The only translation unit that instantiates PCL's filters for PointXYZIRT (and for the
// coloured point below, which carries a frame's colour and label through pcl::VoxelGrid).
#define PCL_NO_PRECOMPILE
#include "preprocess.h"

#include <pcl/common/common.h>
#include <pcl/common/io.h>
#include <pcl/filters/statistical_outlier_removal.h>
#include <pcl/filters/voxel_grid.h>
#include <pcl/search/kdtree.h>

#include <cmath>
#include <limits>
#include <type_traits>

namespace agrimap::preprocess::detail {

// PointXYZIRT plus PCL's packed colour and a label, so that pcl::VoxelGrid's centroid
// averages the colour per channel and takes the most frequent label, as for PointXYZRGBL.
struct EIGEN_ALIGN16 ColouredPoint {
  PCL_ADD_POINT4D;
  PCL_ADD_RGB;
  float intensity;
  std::uint16_t ring;
  float time;
  std::uint32_t label;
  PCL_MAKE_ALIGNED_OPERATOR_NEW
};

}  // namespace agrimap::preprocess::detail

POINT_CLOUD_REGISTER_POINT_STRUCT(
    agrimap::preprocess::detail::ColouredPoint,
    (float, x, x)(float, y, y)(float, z, z)(float, rgb, rgb)(float, intensity, intensity)(
        std::uint16_t, ring, ring)(float, time, time)(std::uint32_t, label, label))

namespace agrimap::preprocess {
namespace {

template <class PointT>
Expected<pcl::PointCloud<PointT>> voxel_grid(const pcl::PointCloud<PointT>& in, double leaf) {
  pcl::PointCloud<PointT> out;
  out.header = in.header;
  PointT lo, hi;
  pcl::getMinMax3D(in, lo, hi);
  const double nx = std::floor((hi.x - lo.x) / leaf) + 1;
  const double ny = std::floor((hi.y - lo.y) / leaf) + 1;
  const double nz = std::floor((hi.z - lo.z) / leaf) + 1;
  if (nx * ny * nz > static_cast<double>(std::numeric_limits<std::int32_t>::max())) {
    return Error{"voxel_size " + std::to_string(leaf) +
                 " m is too small for a cloud this large (voxel indices would overflow); "
                 "use a larger voxel or crop first"};
  }
  pcl::VoxelGrid<PointT> grid;
  grid.setInputCloud(in.makeShared());
  const float l = static_cast<float>(leaf);
  grid.setLeafSize(l, l, l);
  grid.filter(out);
  return out;
}

}  // namespace

pcl::Indices crop_indices(const Cloud& in, const Roi& roi) {
  pcl::Indices kept;
  kept.reserve(in.size());
  for (std::size_t i = 0; i < in.size(); ++i) {
    if (roi.contains(in[i].x, in[i].y, in[i].z)) kept.push_back(static_cast<pcl::index_t>(i));
  }
  return kept;
}

Cloud crop_roi(const Cloud& in, const Roi& roi) {
  Cloud out;
  pcl::copyPointCloud(in, crop_indices(in, roi), out);
  return out;
}

Expected<Cloud> voxel_downsample(const Cloud& in, double leaf) {
  if (in.empty() || leaf <= 0.0) return in;
  return voxel_grid(in, leaf);
}

Expected<PointCloudFrame> voxel_downsample(const PointCloudFrame& in, double leaf) {
  const Cloud& cloud = *in.cloud;
  if (cloud.empty() || leaf <= 0.0) return in;
  PointCloudFrame out = in;
  out.instances.clear();
  const bool rgb = in.has_rgb(), labels = in.labels.size() == cloud.size();
  if (!rgb) out.rgb.clear();
  if (!labels) out.labels.clear();
  if (!rgb && !labels) {
    auto plain = voxel_grid(cloud, leaf);
    if (!plain.ok()) return Error{plain.error()};
    out.cloud = std::make_shared<const Cloud>(std::move(*plain));
    return out;
  }
  pcl::PointCloud<detail::ColouredPoint> coloured;
  coloured.header = cloud.header;
  coloured.resize(cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const auto& p = cloud[i];
    auto& q = coloured[i];
    q.x = p.x, q.y = p.y, q.z = p.z, q.intensity = p.intensity, q.ring = p.ring, q.time = p.time;
    q.r = rgb ? in.rgb[i][0] : 0, q.g = rgb ? in.rgb[i][1] : 0, q.b = rgb ? in.rgb[i][2] : 0;
    q.a = 255;
    q.label = labels ? in.labels[i] : 0;
  }
  auto merged = voxel_grid(coloured, leaf);
  if (!merged.ok()) return Error{merged.error()};
  auto centroids = std::make_shared<Cloud>();
  centroids->header = cloud.header;
  centroids->resize(merged->size());
  out.rgb.resize(rgb ? merged->size() : 0);
  out.labels.resize(labels ? merged->size() : 0);
  for (std::size_t i = 0; i < merged->size(); ++i) {
    const auto& q = (*merged)[i];
    auto& p = (*centroids)[i];
    p.x = q.x, p.y = q.y, p.z = q.z, p.intensity = q.intensity, p.ring = q.ring, p.time = q.time;
    if (rgb) out.rgb[i] = {q.r, q.g, q.b};
    if (labels) out.labels[i] = static_cast<std::uint8_t>(q.label);
  }
  out.cloud = std::move(centroids);
  return out;
}

pcl::Indices outlier_inliers(const Cloud& in, int k, double std_ratio) {
  pcl::Indices kept;
  if (in.size() <= static_cast<std::size_t>(k)) {
    // Too few points to estimate neighbourhood statistics: all are kept.
    kept.resize(in.size());
    for (std::size_t i = 0; i < in.size(); ++i) kept[i] = static_cast<pcl::index_t>(i);
    return kept;
  }
  pcl::StatisticalOutlierRemoval<PointXYZIRT> sor;
  sor.setInputCloud(in.makeShared());
  sor.setMeanK(k);
  sor.setStddevMulThresh(std_ratio);
  sor.filter(kept);
  return kept;
}

Cloud remove_outliers(const Cloud& in, int k, double std_ratio) {
  Cloud out;
  pcl::copyPointCloud(in, outlier_inliers(in, k, std_ratio), out);
  return out;
}

PointCloudFrame select_points(const PointCloudFrame& in, const pcl::Indices& kept) {
  PointCloudFrame out = in;
  auto cloud = std::make_shared<Cloud>();
  pcl::copyPointCloud(*in.cloud, kept, *cloud);
  const std::size_t n = in.cloud->size();
  auto pick = [&kept, n](auto& v) {
    if (v.size() != n) {
      v.clear();  // never matched the cloud: no way to tell which entry is whose
      return;
    }
    std::remove_reference_t<decltype(v)> s;
    s.reserve(kept.size());
    for (const auto i : kept) s.push_back(v[static_cast<std::size_t>(i)]);
    v = std::move(s);
  };
  pick(out.labels);
  pick(out.instances);
  pick(out.rgb);
  out.cloud = std::move(cloud);
  return out;
}

}  // namespace agrimap::preprocess
