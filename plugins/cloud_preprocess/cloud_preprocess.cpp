#include "cloud_preprocess.h"

#include "model/cloud.h"
#include "preprocess.h"

namespace agrimap::preprocess {

using pipeline::ParamSpec;
using pipeline::StepDef;
using pipeline::StepKind;

std::shared_ptr<const pipeline::ParamTable<Config>> param_table() {
  auto t = std::make_shared<pipeline::ParamTable<Config>>();
  Roi wide;  // passes any cloud of up to a kilometre
  t->add_bool({"crop_enabled",
               "Crop to ROI",
               {},
               {},
               {},
               {},
               "",
               "Keep only the points inside the region of interest.",
               {},
               {"crop"}},
              &Config::crop_enabled, true);
  t->add_roi({"roi",
              "Region of interest",
              {},
              {},
              {},
              {},
              "m",
              "Box (min/max x, y, z) and horizontal range band, in the cloud's frame.",
              {},
              {"crop"}},
             &Config::roi, wide);
  t->add_double({"voxel_size",
                 "Voxel size",
                 {},
                 {},
                 0.0,
                 10.0,
                 "m",
                 "Edge of the voxels whose points are merged into their centroid; 0 disables.",
                 {},
                 {"voxel"}},
                &Config::voxel_size, 0.05);
  t->add_bool({"outliers_enabled",
               "Remove outliers",
               {},
               {},
               {},
               {},
               "",
               "Apply statistical outlier removal.",
               {},
               {"outliers"}},
              &Config::outliers_enabled, true);
  t->add_int({"outlier_neighbours",
              "Neighbours",
              {},
              {},
              1,
              1000,
              "",
              "Neighbours whose mean distance characterises a point.",
              {},
              {"outliers"}},
             &Config::outlier_neighbours, 20);
  t->add_double({"outlier_std_ratio",
                 "Std-dev ratio",
                 {},
                 {},
                 0.01,
                 100.0,
                 "",
                 "A point is an outlier when its mean neighbour distance exceeds the cloud "
                 "mean by this many standard deviations.",
                 {},
                 {"outliers"}},
                &Config::outlier_std_ratio, 2.0);
  return t;
}

namespace {

std::string counts(std::size_t before, std::size_t after) {
  return std::to_string(before) + " -> " + std::to_string(after) + " points";
}

}  // namespace

std::shared_ptr<const pipeline::PipelineDef> make_pipeline() {
  pipeline::PipelineBuilder<Config> b("cloud_preprocess", "Cloud preprocessing", param_table());
  b.description(
      "Crops a point cloud to a region of interest, downsamples it on a voxel grid "
      "and removes statistical outliers.");
  b.input({"cloud", "PointCloud2", false, "The cloud to clean."});
  b.exports({"filtered"});
  b.step({"crop", "ROI crop", 1, StepKind::kPerFrame, {"cloud"}, {"cropped"}},
         [](const Config& c, pipeline::StepIO& io, pipeline::Context& ctx) -> std::string {
           const auto& in = io.require<PointCloudFrame>("cloud");
           if (!c.crop_enabled) {
             io.output("cropped", in);
             return {};
           }
           PointCloudFrame out = select_points(in, crop_indices(*in.cloud, c.roi));
           ctx.info("crop: " + counts(in.cloud->size(), out.cloud->size()));
           if (out.cloud->empty() && !in.cloud->empty()) ctx.warn("the ROI contains no points");
           io.output("cropped", std::move(out));
           return {};
         });
  b.step({"voxel", "Voxel downsampling", 1, StepKind::kPerFrame, {"cropped"}, {"downsampled"}},
         [](const Config& c, pipeline::StepIO& io, pipeline::Context& ctx) -> std::string {
           const auto& in = io.require<PointCloudFrame>("cropped");
           auto out = voxel_downsample(in, c.voxel_size);
           if (!out.ok()) return out.error();
           ctx.info("voxel: " + counts(in.cloud->size(), out->cloud->size()));
           io.output("downsampled", std::move(*out));
           return {};
         });
  b.step({"outliers", "Outlier removal", 1, StepKind::kPerFrame, {"downsampled"}, {"filtered"}},
         [](const Config& c, pipeline::StepIO& io, pipeline::Context& ctx) -> std::string {
           const auto& in = io.require<PointCloudFrame>("downsampled");
           if (!c.outliers_enabled) {
             io.output("filtered", in);
             return {};
           }
           PointCloudFrame out = select_points(
               in, outlier_inliers(*in.cloud, c.outlier_neighbours, c.outlier_std_ratio));
           ctx.info("outliers: " + counts(in.cloud->size(), out.cloud->size()));
           io.output("filtered", std::move(out));
           return {};
         });
  return b.build();
}

}  // namespace agrimap::preprocess
