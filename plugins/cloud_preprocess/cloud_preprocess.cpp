#include "cloud_preprocess.h"

#include "model/cloud.h"

namespace agrimap::preprocess {

using pipeline::Context;
using pipeline::StepDef;
using pipeline::StepIO;

std::shared_ptr<const pipeline::ParamTable<Config>> param_table() {
  auto t = std::make_shared<pipeline::ParamTable<Config>>();
  t->param("drop_classes", "Drop classes")
      .help(
          "Classes whose points are removed, as comma-separated codes and ranges: 7,18 drops "
          "LAS noise, 3-5 the vegetation classes. The cloud's own classes (LAS classification, "
          "a recording's label field). Empty (the default) keeps every point.")
      .bind(&Config::classes, &ClassFilterOptions::drop);
  t->param("crop_enabled", "Crop to ROI")
      .help("Keep only the points inside the region of interest (off by default: keeps all).")
      .bind(&Config::crop, &CropOptions::enabled);
  t->param("roi", "Region of interest")
      .unit("m")
      .help(
          "Box (min/max x, y, z) and horizontal range band, in the cloud's frame: metres "
          "from the LAS min corner for a LAS file (feet are converted at open).")
      .bind(&Config::crop, &CropOptions::roi);
  t->param("voxel_size", "Voxel size")
      .range(0.0, 10.0)
      .unit("m")
      .help(
          "Edge of the voxels whose points are merged into their centroid; 0 (the default) "
          "disables. A centroid takes the majority class, the mean colour and the other LAS "
          "fields of its voxel's first point.")
      .bind(&Config::voxel, &VoxelOptions::size);
  t->param("outliers_enabled", "Remove outliers")
      .help("Apply statistical outlier removal (off by default: keeps all).")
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
  t->check([](const Config& c) {
    std::vector<pipeline::Issue> out;
    auto parsed = parse_classes(c.classes.drop);
    if (!parsed.ok()) out.push_back({"drop_classes", parsed.error()});
    return out;
  });
  return t;
}

namespace {

// "removed N of M points (reason)" for the Log, and points_in / points_removed for the
// run's report metrics (keyed by the step: "crop.points_removed").
void log_removed(Context& ctx, std::size_t before, std::size_t after, const std::string& why) {
  ctx.metric("points_in", static_cast<double>(before));
  ctx.metric("points_removed", static_cast<double>(before - after));
  if (after == before) {
    ctx.info("kept all " + std::to_string(before) + " points (" + why + ")");
    return;
  }
  ctx.info("removed " + std::to_string(before - after) + " of " + std::to_string(before) +
           " points (" + why + ")");
}

Status run_classes(const ClassFilterOptions& c, StepIO& io, Context& ctx) {
  const auto& in = io.require<PointCloudFrame>("cloud");
  auto drop = parse_classes(c.drop);
  if (!drop.ok()) return Error{"drop_classes: " + drop.error()};
  if (drop->empty()) {
    io.output("classified", in);
    return {};
  }
  if (!in.cloud || in.labels.size() != in.cloud->size()) {
    ctx.warn("drop_classes '" + c.drop + "': the cloud has no classes; no point removed");
    io.output("classified", in);
    return {};
  }
  PointCloudFrame out = subset_points(in, class_kept(in.labels, *drop));
  log_removed(ctx, in.cloud->size(), out.cloud->size(), "of the classes " + c.drop);
  io.output("classified", std::move(out));
  return {};
}

Status run_crop(const CropOptions& c, StepIO& io, Context& ctx) {
  const auto& in = io.require<PointCloudFrame>("classified");
  if (!c.enabled) {
    io.output("cropped", in);
    return {};
  }
  PointCloudFrame out = subset_points(in, crop_indices(*in.cloud, c.roi));
  log_removed(ctx, in.cloud->size(), out.cloud->size(), "outside the ROI " + to_string(c.roi));
  if (out.cloud->empty() && !in.cloud->empty()) ctx.warn("the ROI contains no points");
  io.output("cropped", std::move(out));
  return {};
}

Status run_voxel(const VoxelOptions& c, StepIO& io, Context& ctx) {
  const auto& in = io.require<PointCloudFrame>("cropped");
  auto out = voxel_downsample(in, c.size);
  if (!out.ok()) return Error{out.error()};
  if (c.size > 0.0) {
    log_removed(ctx, in.cloud->size(), out->cloud->size(),
                "merged into the centroids of " + std::to_string(c.size) + " m voxels");
  }
  io.output("downsampled", std::move(*out));
  return {};
}

Status run_outliers(const OutlierOptions& c, StepIO& io, Context& ctx) {
  const auto& in = io.require<PointCloudFrame>("downsampled");
  if (!c.enabled) {
    io.output("filtered", in);
    return {};
  }
  PointCloudFrame out = subset_points(in, outlier_inliers(*in.cloud, c.neighbours, c.std_ratio));
  log_removed(ctx, in.cloud->size(), out.cloud->size(),
              "statistical outliers, " + std::to_string(c.neighbours) + " neighbours, " +
                  std::to_string(c.std_ratio) + " std-dev");
  io.output("filtered", std::move(out));
  return {};
}

}  // namespace

std::shared_ptr<const pipeline::PipelineDef> make_pipeline() {
  pipeline::PipelineBuilder<Config> b("cloud_preprocess", "Cloud preprocessing", param_table());
  b.description(
      "Drops points of chosen classes, crops a point cloud to a region of interest, "
      "downsamples it on a voxel grid and removes statistical outliers.");
  b.input(pipeline::InputSpec::stream("cloud", "PointCloud2").describe("The cloud to clean."));
  b.exports({"filtered"});
  b.step(StepDef::per_frame("classes", "Class filter").reads({"cloud"}).writes({"classified"}),
         run_classes, &Config::classes);
  b.step(StepDef::per_frame("crop", "ROI crop").reads({"classified"}).writes({"cropped"}), run_crop,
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
