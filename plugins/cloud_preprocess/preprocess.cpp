// The only translation unit that instantiates PCL's filters for PointXYZIRT (and for the
// coloured point below, which carries a frame's colour and label through pcl::VoxelGrid).
#define PCL_NO_PRECOMPILE
#include "preprocess.h"

#include <pcl/common/common.h>
#include <pcl/common/io.h>
#include <pcl/filters/statistical_outlier_removal.h>
#include <pcl/filters/voxel_grid.h>
#include <pcl/search/kdtree.h>

#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <sstream>
#include <unordered_map>
#include <utility>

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

constexpr double kMaxVoxels = static_cast<double>(std::numeric_limits<std::int32_t>::max());

// A voxel index as pcl::VoxelGrid computes it: floor(coordinate * (1 / leaf)), in float.
std::int64_t voxel_cell(float v, float inverse_leaf) {
  return static_cast<std::int64_t>(std::floor(v * inverse_leaf));
}

struct VoxelKeyHash {
  std::size_t operator()(const std::array<std::int64_t, 3>& k) const {
    return std::hash<std::int64_t>()(k[0] * 73856093 ^ k[1] * 19349663 ^ k[2] * 83492791);
  }
};

// For each centroid, the source record of the first input point of its voxel: the fields a
// centroid does not model (returns, GPS time, flags ...) come from that point, exactly so
// for a voxel of one point. Null when a centroid lies outside its voxel (float rounding).
std::shared_ptr<const PointRecords> first_records(const PointCloudFrame& in, const Cloud& centroids,
                                                  double leaf) {
  const float inv = 1.0f / static_cast<float>(leaf);
  auto key = [inv](const PointXYZIRT& p) {
    return std::array<std::int64_t, 3>{voxel_cell(p.x, inv), voxel_cell(p.y, inv),
                                       voxel_cell(p.z, inv)};
  };
  std::unordered_map<std::array<std::int64_t, 3>, pcl::index_t, VoxelKeyHash> first;
  for (std::size_t i = 0; i < in.cloud->size(); ++i) {
    first.emplace(key((*in.cloud)[i]), static_cast<pcl::index_t>(i));  // keeps the first
  }
  pcl::Indices reps;
  reps.reserve(centroids.size());
  for (const auto& c : centroids) {
    const auto it = first.find(key(c));
    if (it == first.end()) return nullptr;
    reps.push_back(it->second);
  }
  PointCloudFrame records_only;
  records_only.cloud = in.cloud;
  records_only.records = in.records;
  return subset_points(records_only, reps).records;
}

template <class PointT>
pcl::PointCloud<PointT> voxel_grid_once(const pcl::PointCloud<PointT>& in, float leaf) {
  pcl::PointCloud<PointT> out;
  pcl::VoxelGrid<PointT> grid;
  grid.setInputCloud(in.makeShared());
  grid.setLeafSize(leaf, leaf, leaf);
  grid.filter(out);
  return out;
}

template <class PointT>
Expected<pcl::PointCloud<PointT>> voxel_grid(const pcl::PointCloud<PointT>& in, double leaf) {
  PointT lo, hi;
  pcl::getMinMax3D(in, lo, hi);
  const float inv = 1.0f / static_cast<float>(leaf);
  auto cell = [inv](float v) { return voxel_cell(v, inv); };
  const double nx = static_cast<double>(cell(hi.x) - cell(lo.x) + 1);
  const double ny = static_cast<double>(cell(hi.y) - cell(lo.y) + 1);
  const double nz = static_cast<double>(cell(hi.z) - cell(lo.z) + 1);
  pcl::PointCloud<PointT> out;
  if (nx * ny * nz <= kMaxVoxels / 2) {
    out = voxel_grid_once(in, static_cast<float>(leaf));
    out.header = in.header;
    return out;
  }
  if (nz > kMaxVoxels / 2) {
    return Error{"voxel_size " + std::to_string(leaf) + " m is too small for a cloud " +
                 std::to_string(hi.z - lo.z) + " m high (its voxel column overflows PCL's index)"};
  }
  // Tiles of whole voxel columns, tx by ty voxels, each within PCL's index; their borders are
  // voxel borders, so the centroids are those of one grid over the whole cloud.
  const auto ty = static_cast<std::int64_t>(std::min(ny, std::floor(kMaxVoxels / 2 / nz)));
  const auto tx = static_cast<std::int64_t>(std::min(nx, std::floor(kMaxVoxels / 2 / (nz * ty))));
  std::map<std::pair<std::int64_t, std::int64_t>, pcl::Indices> tiles;
  for (std::size_t i = 0; i < in.size(); ++i) {
    const auto& p = in[i];
    tiles[{(cell(p.x) - cell(lo.x)) / tx, (cell(p.y) - cell(lo.y)) / ty}].push_back(
        static_cast<pcl::index_t>(i));
  }
  for (const auto& tile : tiles) {
    pcl::PointCloud<PointT> part;
    pcl::copyPointCloud(in, tile.second, part);
    out += voxel_grid_once(part, static_cast<float>(leaf));
  }
  out.header = in.header;
  return out;
}

}  // namespace

Expected<std::vector<std::uint8_t>> parse_classes(const std::string& text) {
  std::array<bool, 256> named{};
  std::stringstream in(text);
  std::string part;
  auto code = [](const std::string& s, int* out) {
    const auto b = s.find_first_not_of(" \t"), e = s.find_last_not_of(" \t");
    if (b == std::string::npos) return false;
    const std::string t = s.substr(b, e - b + 1);
    if (t.empty() || t.size() > 3 || t.find_first_not_of("0123456789") != std::string::npos) {
      return false;
    }
    *out = std::stoi(t);
    return *out <= 255;
  };
  while (std::getline(in, part, ',')) {
    if (part.find_first_not_of(" \t") == std::string::npos) continue;  // "7,,18" or "7, "
    const auto dash = part.find('-');
    int lo = 0, hi = 0;
    const bool ok = dash == std::string::npos
                        ? code(part, &lo) && code(part, &hi)
                        : code(part.substr(0, dash), &lo) && code(part.substr(dash + 1), &hi);
    if (!ok || lo > hi) {
      return Error{"'" + part + "' is not a class code 0-255 or a range of them such as 3-5"};
    }
    for (int c = lo; c <= hi; ++c) named[static_cast<std::size_t>(c)] = true;
  }
  std::vector<std::uint8_t> out;
  for (int c = 0; c < 256; ++c) {
    if (named[static_cast<std::size_t>(c)]) out.push_back(static_cast<std::uint8_t>(c));
  }
  return out;
}

pcl::Indices class_kept(const std::vector<std::uint8_t>& labels,
                        const std::vector<std::uint8_t>& drop) {
  std::array<bool, 256> dropped{};
  for (std::uint8_t c : drop) dropped[c] = true;
  pcl::Indices kept;
  kept.reserve(labels.size());
  for (std::size_t i = 0; i < labels.size(); ++i) {
    if (!dropped[labels[i]]) kept.push_back(static_cast<int>(i));
  }
  return kept;
}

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

namespace {

Expected<PointCloudFrame> merge_voxels(const PointCloudFrame& in, double leaf) {
  const Cloud& cloud = *in.cloud;
  if (cloud.empty() || leaf <= 0.0) return in;
  PointCloudFrame out = in;
  out.instances.clear();
  out.records.reset();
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

}  // namespace

Expected<PointCloudFrame> voxel_downsample(const PointCloudFrame& in, double leaf) {
  auto out = merge_voxels(in, leaf);
  if (out.ok() && in.has_records() && !in.cloud->empty() && leaf > 0.0) {
    out->records = first_records(in, *out->cloud, leaf);
  }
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

}  // namespace agrimap::preprocess
