#include "cloud_preprocess.h"

#include "model/cloud.h"

namespace agrimap::preprocess {

using pipeline::Context;
using pipeline::StepDef;
using pipeline::StepIO;

std::shared_ptr<const pipeline::ParamTable<Config>> param_table() {
  auto t = std::make_shared<pipeline::ParamTable<Config>>();
  t->param("crop_enabled", "Crop to ROI")
      .help("Keep only the points inside the region of interest.")
      .bind(&Config::crop, &CropOptions::enabled);
  t->param("roi", "Region of interest")
      .unit("m")
      .help("Box (min/max x, y, z) and horizontal range band, in the cloud's frame.")
      .bind(&Config::crop, &CropOptions::roi);
  t->param("voxel_size", "Voxel size")
      .range(0.0, 10.0)
      .unit("m")
      .help("Edge of the voxels whose points are merged into their centroid; 0 disables.")
      .bind(&Config::voxel, &VoxelOptions::size);
  t->param("outliers_enabled", "Remove outliers")
      .help("Apply statistical outlier removal.")
      .bind(&Config::outliers, &OutlierOptions::enabled);
  t->param("outlier_neighbours", "Neighbours")
      .range(1, 1000)
      .help("Neighbours whose mean distance characterises a point.")
      .bind(&Config::outliers, &OutlierOptions::neighbours);
  t->param("outlier_std_ratio", "Std-dev ratio")
      .range(0.01, 100.0)
      .help(
          "A point is an outlier when its mean neighbour distance exceeds the cloud mean by "
          "this many standard deviations.")
      .bind(&Config::outliers, &OutlierOptions::std_ratio);
  return t;
}

namespace {

std::string counts(std::size_t before, std::size_t after) {
  return std::to_string(before) + " -> " + std::to_string(after) + " points";
}

Status run_crop(const CropOptions& c, StepIO& io, Context& ctx) {
  const auto& in = io.require<PointCloudFrame>("cloud");
  if (!c.enabled) {
    io.output("cropped", in);
    return {};
  }
  PointCloudFrame out = select_points(in, crop_indices(*in.cloud, c.roi));
  ctx.info("crop: " + counts(in.cloud->size(), out.cloud->size()));
  if (out.cloud->empty() && !in.cloud->empty()) ctx.warn("the ROI contains no points");
  io.output("cropped", std::move(out));
  return {};
}

Status run_voxel(const VoxelOptions& c, StepIO& io, Context& ctx) {
  const auto& in = io.require<PointCloudFrame>("cropped");
  auto out = voxel_downsample(in, c.size);
  if (!out.ok()) return Error{out.error()};
  ctx.info("voxel: " + counts(in.cloud->size(), out->cloud->size()));
  io.output("downsampled", std::move(*out));
  return {};
}

Status run_outliers(const OutlierOptions& c, StepIO& io, Context& ctx) {
  const auto& in = io.require<PointCloudFrame>("downsampled");
  if (!c.enabled) {
    io.output("filtered", in);
    return {};
  }
  PointCloudFrame out = select_points(in, outlier_inliers(*in.cloud, c.neighbours, c.std_ratio));
  ctx.info("outliers: " + counts(in.cloud->size(), out.cloud->size()));
  io.output("filtered", std::move(out));
  return {};
}

}  // namespace

std::shared_ptr<const pipeline::PipelineDef> make_pipeline() {
  pipeline::PipelineBuilder<Config> b("cloud_preprocess", "Cloud preprocessing", param_table());
  b.description(
      "Crops a point cloud to a region of interest, downsamples it on a voxel grid "
      "and removes statistical outliers.");
  b.input(pipeline::InputSpec::stream("cloud", "PointCloud2").describe("The cloud to clean."));
  b.exports({"filtered"});
  b.step(StepDef::per_frame("crop", "ROI crop").reads({"cloud"}).writes({"cropped"}), run_crop,
         &Config::crop);
  b.step(
      StepDef::per_frame("voxel", "Voxel downsampling").reads({"cropped"}).writes({"downsampled"}),
      run_voxel, &Config::voxel);
  b.step(
      StepDef::per_frame("outliers", "Outlier removal").reads({"downsampled"}).writes({"filtered"}),
      run_outliers, &Config::outliers);
  return b.build();
}

}  // namespace agrimap::preprocess
