#include "pipeline/preset.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "pipeline/registry.h"

namespace agrimap::pipeline {
namespace {

namespace fs = std::filesystem;

struct Cfg {
  double sigma = 0.05;  // [m]
  int rounds = 1;
  bool odometry = true;
};

std::shared_ptr<const PipelineDef> def() {
  auto t = std::make_shared<ParamTable<Cfg>>();
  t->param("sigma", "Sigma").range(0.001, 1.0).unit("m").bind(&Cfg::sigma);
  t->param("rounds", "Rounds").range(1, 20).bind(&Cfg::rounds);
  t->param("use_odometry", "Odometry").bind(&Cfg::odometry);
  t->check([](const Cfg& c) -> std::vector<Issue> {
    if (c.rounds > 10 && c.sigma > 0.5) return {{"rounds", "too many rounds for that sigma"}};
    return {};
  });
  PipelineBuilder<Cfg> b("scan", "Scan", t);
  b.step(StepDef::batch("s", "S"), [](const Cfg&, StepIO&, Context&) { return Status(); });
  return b.build();
}

const PipelineLookup lookup = [](const std::string& id) { return id == "scan" ? def() : nullptr; };

std::string preset_text(const std::string& name, const std::string& params) {
  return R"({"agrimap_preset": 1, "name": ")" + name +
         R"(", "pipeline": "scan", "description": "d", "parameters": {)" + params + "}}";
}

std::string error_of(const std::string& text) {
  auto p = parse_preset(text, "p.json", lookup);
  return p.ok() ? std::string() : p.error();
}

TEST(Preset, ParsesAndAppliesOverTheDefaults) {
  auto p = parse_preset(preset_text("carmen-keyframes", R"("sigma": 0.15, "use_odometry": false)"),
                        "p.json", lookup);
  ASSERT_TRUE(p.ok()) << p.error();
  EXPECT_EQ(p->name, "carmen-keyframes");
  EXPECT_EQ(p->values.size(), 2u);
  const ParamValues v = with_preset(def()->defaults(), *p);
  EXPECT_EQ(std::get<double>(v.at("sigma")), 0.15);
  EXPECT_EQ(std::get<std::int64_t>(v.at("rounds")), 1);
  // What a project records beside the preset's name: the values that differ from it.
  ParamValues run = v;
  run["rounds"] = std::int64_t{5};
  EXPECT_EQ(differing_values(*def(), &*p, run), (ParamValues{{"rounds", std::int64_t{5}}}));
  EXPECT_EQ(differing_values(*def(), nullptr, run).size(), 3u);
  // Written and read back, the same preset.
  auto again = parse_preset(preset_to_text(*p), "q.json", lookup);
  ASSERT_TRUE(again.ok()) << again.error();
  EXPECT_EQ(again->values, p->values);
}

TEST(Preset, ErrorsNameTheFileAndTheKey) {
  EXPECT_EQ(error_of(preset_text("a", R"("sgima": 0.1)")),
            "p.json: parameter 'sgima' is unknown or unused in pipeline 'scan'");
  EXPECT_EQ(error_of(preset_text("a", R"("sigma": 7)")),
            "p.json: parameter 'sigma': must be at most 1 m");
  EXPECT_EQ(error_of(preset_text("a", R"("sigma": "wide")")).find("p.json: parameter 'sigma'"), 0u);
  EXPECT_EQ(error_of(preset_text("a", R"("sigma": 0.9, "rounds": 12)")),
            "p.json: parameter 'rounds': too many rounds for that sigma");
  EXPECT_EQ(error_of(preset_text("Big Name", "")),
            "p.json: name 'Big Name' must be lower-case letters, digits, '.' and '-' (e.g. "
            "carmen-keyframes)");
  EXPECT_EQ(error_of(R"({"agrimap_preset": 1, "name": "a", "pipeline": "nope", "parameters": {}})"),
            "p.json: pipeline 'nope' is not installed");
  EXPECT_EQ(error_of(R"({"agrimap_preset": 2})"),
            "p.json: schema version 2 is not supported (1 is)");
  EXPECT_EQ(error_of(R"({"agrimap_preset": 1, "nmae": "a"})"), "p.json: unknown key 'nmae'");
  EXPECT_EQ(error_of("{"), error_of("{"));  // deterministic
  EXPECT_EQ(error_of("{").rfind("p.json: not valid JSON", 0), 0u);
}

class OnePipeline : public Plugin {
 public:
  PluginInfo info() const override { return {"one", "1.0", "One", "", ""}; }
  std::vector<std::shared_ptr<const PipelineDef>> pipelines() const override { return {def()}; }
};

TEST(Preset, RegistryLoadsFoldersAndReportsBadFilesByPath) {
  const fs::path dir = fs::temp_directory_path() / ("agrimap_presets_" + std::to_string(getpid()));
  fs::create_directories(dir / "shipped");
  fs::create_directories(dir / "user");
  auto write = [](const fs::path& p, const std::string& text) { std::ofstream(p) << text; };
  write(dir / "shipped" / "a.json", preset_text("wide", R"("sigma": 0.5)"));
  write(dir / "shipped" / "b.json", preset_text("narrow", R"("sigma": 0.01)"));
  write(dir / "user" / "a.json", preset_text("mine", R"("rounds": 3)"));
  write(dir / "user" / "b.json", preset_text("wide", R"("sigma": 0.4)"));   // name taken
  write(dir / "user" / "c.json", preset_text("broken", R"("rounds": 0)"));  // out of range
  write(dir / "user" / "notes.txt", "not a preset");
  PluginRegistry r;
  r.add(std::make_unique<OnePipeline>());
  EXPECT_EQ(r.load_presets((dir / "shipped").string(), false), 2u);
  EXPECT_EQ(r.load_presets((dir / "user").string(), true), 1u);
  EXPECT_EQ(r.load_presets((dir / "missing").string(), true), 0u);
  std::vector<std::string> names;
  for (const Preset* p : r.presets("scan")) names.push_back(p->name + (p->user ? "*" : ""));
  EXPECT_EQ(names, (std::vector<std::string>{"narrow", "wide", "mine*"}));
  ASSERT_EQ(r.failures().size(), 2u);
  EXPECT_EQ(r.failures()[0].path, (dir / "user" / "b.json").string());
  EXPECT_NE(r.failures()[0].reason.find("already defined in"), std::string::npos);
  EXPECT_EQ(r.failures()[1].reason,
            (dir / "user" / "c.json").string() + ": parameter 'rounds': must be at least 1");
  ASSERT_NE(r.find_preset("scan", "mine"), nullptr);
  EXPECT_EQ(r.find_preset("scan", "nope"), nullptr);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace agrimap::pipeline
