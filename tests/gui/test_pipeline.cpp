#include "test_pipeline.h"

#include <chrono>
#include <thread>

#include "model/cloud.h"
#include "pipeline/pipeline.h"

namespace agrimap::gui_test {
namespace {

using namespace agrimap::pipeline;

struct Config {
  bool flag;
  int a;
  int b;
  double delay;  // [s]
  std::string mode;
  std::string note;
  std::string file;
  Roi roi;
};

ParamSpec spec(const std::string& key, const std::string& help, std::optional<double> min = {},
               std::optional<double> max = {}, const std::string& unit = "") {
  ParamSpec s;
  s.key = key;
  s.label = key;
  s.help = help;
  s.min = min;
  s.max = max;
  s.unit = unit;
  s.affects = {"slow_copy"};
  if (key == "file") s.file_filter = "*.pcd";
  return s;
}

std::shared_ptr<const PipelineDef> make_pipeline() {
  auto t = std::make_shared<ParamTable<Config>>();
  t->add_bool(spec("flag", "A switch."), &Config::flag, true)
      .add_int(spec("a", "Lower count.", 0, 10), &Config::a, 2)
      .add_int(spec("b", "Upper count; must exceed a.", 0, 10), &Config::b, 5)
      .add_double(spec("delay", "Time the step takes.", 0, 30, "s"), &Config::delay, 0.0)
      .add_enum(spec("mode", "A choice."), &Config::mode, "fast", {"fast", "exact"})
      .add_string(spec("note", "Free text."), &Config::note, "")
      .add_file(spec("file", "A file."), &Config::file, "")
      .add_roi(spec("roi", "Region kept.", {}, {}, "m"), &Config::roi, Roi{})
      .check([](const Config& c) {
        std::vector<Issue> out;
        if (c.b <= c.a) out.push_back({"b", "must be greater than a"});
        return out;
      });
  StepDef def;
  def.id = "slow_copy";
  def.label = "Slow copy";
  def.inputs = {"cloud"};
  def.outputs = {"copy"};
  return PipelineBuilder<Config>("gui_test", "GUI test", t)
      .description("Copies every second point, slowly.")
      .input({"cloud", "PointCloud2", false, "any cloud"})
      .step(def,
            [](const Config& c, StepIO& io, Context& ctx) -> std::string {
              const auto end =
                  std::chrono::steady_clock::now() + std::chrono::duration<double>(c.delay);
              while (std::chrono::steady_clock::now() < end && !ctx.cancelled()) {
                std::this_thread::sleep_for(std::chrono::milliseconds(10));
              }
              const auto& in = io.require<PointCloudFrame>("cloud");
              auto cloud = std::make_shared<Cloud>();
              for (std::size_t i = 0; i < in.cloud->size(); i += 2)
                cloud->push_back((*in.cloud)[i]);
              PointCloudFrame out = in;
              out.cloud = cloud;
              io.output("copy", out);
              ctx.info("copied " + std::to_string(cloud->size()) + " points");
              return {};
            })
      .build();
}

class TestPlugin : public Plugin {
 public:
  PluginInfo info() const override { return {"gui_test", "1.0.0", "GUI test", "", ""}; }
  std::vector<std::shared_ptr<const PipelineDef>> pipelines() const override {
    return {make_pipeline()};
  }
};

}  // namespace

void add_test_plugin(PluginRegistry& registry) { registry.add(std::make_unique<TestPlugin>()); }

}  // namespace agrimap::gui_test
