// Registration shell of the cloud-preprocessing plugin.
#include "cloud_preprocess.h"
#include "pipeline/plugin_api.h"

namespace {

class CloudPreprocessPlugin : public agrimap::pipeline::Plugin {
 public:
  agrimap::pipeline::PluginInfo info() const override {
    return {"cloud_preprocess", "1.0.0", "Cloud preprocessing", "",
            "ROI crop, voxel downsampling and statistical outlier removal (PCL)."};
  }
  std::vector<std::shared_ptr<const agrimap::pipeline::PipelineDef>> pipelines() const override {
    return {agrimap::preprocess::make_pipeline()};
  }
};

}  // namespace

AGRIMAP_DECLARE_PLUGIN(CloudPreprocessPlugin)
