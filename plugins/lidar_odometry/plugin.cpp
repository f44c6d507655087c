// Registration shell of the lidar_odometry plugin.
#include "pipeline/plugin_api.h"
#include "pipelines.h"

namespace {

class LidarOdometryPlugin : public agrimap::pipeline::Plugin {
 public:
  agrimap::pipeline::PluginInfo info() const override {
    return {"lidar_odometry", "0.1.0", "LiDAR odometry baselines",
            "Generalized-ICP (Segal et al. 2009); LOAM (Zhang & Singh 2014) as A-LOAM",
            "Frame-to-frame GICP odometry and A-LOAM-style feature odometry with mapping: the "
            "baselines of the maize semantic-LOAM paper."};
  }
  std::vector<std::shared_ptr<const agrimap::pipeline::PipelineDef>> pipelines() const override {
    return {agrimap::lidar_odometry::make_gicp_pipeline(),
            agrimap::lidar_odometry::make_loam_pipeline()};
  }
};

}  // namespace

AGRIMAP_DECLARE_PLUGIN(LidarOdometryPlugin)
