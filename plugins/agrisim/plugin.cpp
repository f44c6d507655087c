// Registration shell of agrisim.
#include "greenhouse_pipeline.h"
#include "orchard_pipeline.h"
#include "pipeline/plugin_api.h"

namespace {

class AgrisimPlugin : public agrimap::pipeline::Plugin {
 public:
  agrimap::pipeline::PluginInfo info() const override {
    return {"agrisim", "0.1.0", "agrisim scene simulator",
            "Greenhouse scene after: Design and experiments with a SLAM system for "
            "low-density canopy environments in greenhouses based on an improved "
            "Cartographer framework",
            "Ray-cast agricultural scenes (Embree) written as real recordings with ground "
            "truth."};
  }
  std::vector<std::shared_ptr<const agrimap::pipeline::PipelineDef>> pipelines() const override {
    return {agrisim::make_greenhouse_pipeline(), agrisim::make_orchard_pipeline()};
  }
};

}  // namespace

AGRIMAP_DECLARE_PLUGIN(AgrisimPlugin)
