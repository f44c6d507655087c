// Registration shell of the maize_loam plugin.
#include "pipeline/plugin_api.h"
#include "pipelines.h"

namespace {

class MaizeLoamPlugin : public agrimap::pipeline::Plugin {
 public:
  agrimap::pipeline::PluginInfo info() const override {
    return {"maize_loam", "0.1.0", "Maize-stalk semantic LOAM",
            "LiDAR odometry and mapping in maize fields based on stalk instance segmentation",
            "Piecewise ground filter, stalk lines as landmarks, point-to-line odometry and "
            "mapping."};
  }
  std::vector<std::shared_ptr<const agrimap::pipeline::PipelineDef>> pipelines() const override {
    return {agrimap::maize::make_maize_loam_pipeline()};
  }
};

}  // namespace

AGRIMAP_DECLARE_PLUGIN(MaizeLoamPlugin)
