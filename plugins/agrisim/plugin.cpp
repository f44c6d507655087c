// Registration shell of agrisim.
#include "greenhouse_pipeline.h"
#include "maize_pipeline.h"
#include "orchard_pipeline.h"
#include "pipeline/plugin_api.h"
#include "uav_pipeline.h"

namespace {

class AgrisimPlugin : public agrimap::pipeline::Plugin {
 public:
  agrimap::pipeline::PluginInfo info() const override {
    return {"agrisim", "0.1.0", "agrisim scene simulator",
            "Greenhouse scene after: Design and experiments with a SLAM system for "
            "low-density canopy environments in greenhouses based on an improved "
            "Cartographer framework; orchard after the phase-correlation orchard SLAM paper; "
            "maize after the semantic LOAM maize-field paper; UAV survey after: Cooperative "
            "lane mapping for autonomous mobile robots in horticulture by aerial "
            "photogrammetry",
            "Ray-cast agricultural scenes (Embree) written as real recordings with ground "
            "truth."};
  }
  std::vector<std::shared_ptr<const agrimap::pipeline::PipelineDef>> pipelines() const override {
    namespace sim = agrimap::agrisim;
    return {sim::make_greenhouse_pipeline(), sim::make_orchard_pipeline(),
            sim::make_maize_pipeline(), sim::make_uav_pipeline()};
  }
};

}  // namespace

AGRIMAP_DECLARE_PLUGIN(AgrisimPlugin)
