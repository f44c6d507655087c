// Registration shell of the afpcp_slam plugin.
#include "pipeline/plugin_api.h"
#include "pipelines.h"

namespace {

class AfpcpSlamPlugin : public agrimap::pipeline::Plugin {
 public:
  agrimap::pipeline::PluginInfo info() const override {
    return {"afpcp_slam", "0.1.0", "AF-PCP SLAM",
            "Design and experiments with a SLAM system for low-density canopy environments in "
            "greenhouses based on an improved Cartographer framework",
            "AF-PCP SLAM (height-band projection of a 16-ring LiDAR, odometry deskew) and its "
            "Cartographer 2D control group."};
  }
  std::vector<std::shared_ptr<const agrimap::pipeline::PipelineDef>> pipelines() const override {
    return {agrimap::afpcp::make_afpcp_pipeline(), agrimap::afpcp::make_cartographer2d_pipeline(),
            agrimap::afpcp::make_scan_pipeline()};
  }
};

}  // namespace

AGRIMAP_DECLARE_PLUGIN(AfpcpSlamPlugin)
