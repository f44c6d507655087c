// Registration shell of the UAV lane-mapping plugin.
#include "pipeline/plugin_api.h"
#include "uav_lanes.h"

namespace {

class UavLanesPlugin : public agrimap::pipeline::Plugin {
 public:
  agrimap::pipeline::PluginInfo info() const override {
    return {"uav_lanes", "1.0.0", "UAV lane mapping", "",
            "CSF ground filter, grid and structure maps, Voronoi lane graph and Dijkstra lanes "
            "from a UAV cloud of an orchard."};
  }
  std::vector<std::shared_ptr<const agrimap::pipeline::PipelineDef>> pipelines() const override {
    return {agrimap::uav::make_pipeline()};
  }
};

}  // namespace

AGRIMAP_DECLARE_PLUGIN(UavLanesPlugin)
