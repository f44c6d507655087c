// A minimal plugin for the registry tests.
#include "pipeline/plugin_api.h"

namespace {

struct Cfg {
  double x = 0.5;  // [m]
};

class GoodPlugin : public agrimap::pipeline::Plugin {
 public:
  agrimap::pipeline::PluginInfo info() const override {
    return {"test_good", "0.0.1", "Test plugin", "Nobody et al. 2026", "for tests"};
  }
  std::vector<std::shared_ptr<const agrimap::pipeline::PipelineDef>> pipelines() const override {
    auto t = std::make_shared<agrimap::pipeline::ParamTable<Cfg>>();
    t->param("x", "X").range(0.0, 1.0).unit("m").help("a value").bind(&Cfg::x);
    agrimap::pipeline::PipelineBuilder<Cfg> b("test_good_pipeline", "Good", t);
    b.step(agrimap::pipeline::StepDef::per_frame("only", "Only"),
           [](const Cfg&, agrimap::pipeline::StepIO&, agrimap::pipeline::Context&) {
             return agrimap::Status();
           });
    return {b.build()};
  }
};

}  // namespace

AGRIMAP_DECLARE_PLUGIN(GoodPlugin)
