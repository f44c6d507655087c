#include "test_pipeline.h"

#include <chrono>
#include <thread>

#include "model/cloud.h"
#include "pipeline/pipeline.h"

namespace agrimap::gui_test {
namespace {

using namespace agrimap::pipeline;

struct Config {
  bool flag = true;
  int a = 2;
  int b = 5;
  double delay = 0.0;  // [s]
  std::string mode = "fast";
  std::string note;
  std::string file;
  Roi roi;
};

Status slow_copy(const Config& c, StepIO& io, Context& ctx) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(c.delay);
  while (std::chrono::steady_clock::now() < end && !ctx.cancelled()) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  const auto& in = io.require<PointCloudFrame>("cloud");
  auto cloud = std::make_shared<Cloud>();
  for (std::size_t i = 0; i < in.cloud->size(); i += 2) cloud->push_back((*in.cloud)[i]);
  PointCloudFrame out = in;
  out.cloud = cloud;
  io.output("copy", out);
  ctx.info("copied " + std::to_string(cloud->size()) + " points");
  return {};
}

std::shared_ptr<const PipelineDef> make_pipeline() {
  auto t = std::make_shared<ParamTable<Config>>();
  t->param("flag", "flag").help("A switch.").bind(&Config::flag);
  t->param("a", "a").range(0, 10).help("Lower count.").bind(&Config::a);
  t->param("b", "b").range(0, 10).help("Upper count; must exceed a.").bind(&Config::b);
  t->param("delay", "delay")
      .range(0, 30)
      .unit("s")
      .help("Time the step takes.")
      .bind(&Config::delay);
  t->param("mode", "mode").choices({"fast", "exact"}).help("A choice.").bind(&Config::mode);
  t->param("note", "note").help("Free text.").bind(&Config::note);
  t->param("file", "file").file("*.pcd").help("A file.").bind(&Config::file);
  t->param("roi", "roi").unit("m").help("Region kept.").bind(&Config::roi);
  t->check([](const Config& c) {
    std::vector<Issue> out;
    if (c.b <= c.a) out.push_back({"b", "must be greater than a"});
    return out;
  });
  // One step that reads the whole config.
  return PipelineBuilder<Config>("gui_test", "GUI test", t)
      .description("Copies every second point, slowly.")
      .input(InputSpec::stream("cloud", "PointCloud2").describe("any cloud"))
      .step(StepDef::per_frame("slow_copy", "Slow copy").reads({"cloud"}).writes({"copy"}),
            slow_copy)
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
