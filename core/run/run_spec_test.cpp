#include "run/run_spec.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "io/ros1/rosbag_writer.h"
#include "pipeline/hash.h"
#include "run/bind_source.h"
#include "run/run_export.h"

namespace agrimap::run {
namespace {

namespace fs = std::filesystem;

// A pipeline built field by field: one PointCloud2 input, one double parameter in [0, 1].
std::shared_ptr<const pipeline::PipelineDef> def() {
  auto d = std::make_shared<pipeline::PipelineDef>();
  d->id = "p";
  d->inputs.push_back({"cloud", "PointCloud2"});
  pipeline::ParamSpec voxel;
  voxel.key = "voxel";
  voxel.type = pipeline::ParamType::kDouble;
  voxel.default_value = 0.1;
  voxel.min = 0.0;
  voxel.max = 1.0;
  d->params.push_back(voxel);
  d->exports = {"filtered"};
  return d;
}

const PipelineLookup lookup = [](const std::string& id) { return id == "p" ? def() : nullptr; };

class RunSpecTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("agrimap_run_spec_test_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string write(const std::string& name, const std::string& text) {
    const std::string path = (dir_ / name).string();
    std::ofstream(path) << text;
    return path;
  }
  // A project on input.bin with `edits` (a JSON list).
  std::string project(const std::string& edits) {
    write("input.bin", "abc");
    return write("p.json", R"({"agrimap_project": 1, "inputs": [{"path": "input.bin"}],
      "streams": {"cloud": "/b"}, "pipeline": {"id": "p"}, "parameters": {"voxel": 0.5},
      "edits": )" + edits + "}");
  }

  fs::path dir_;
};

TEST_F(RunSpecTest, OpensAProjectWithTypedEditsAndResolvedInputs) {
  const std::string path = project(R"([{"kind": "line", "product": "map", "value": "free",
    "radius": 0.2, "from": [0, 0], "to": [1, 2]}])");
  auto spec = open_project(path, lookup);
  ASSERT_TRUE(spec.ok()) << spec.error();
  ASSERT_EQ(spec->inputs.size(), 1u);
  EXPECT_EQ(spec->input(), (dir_ / "input.bin").string());
  EXPECT_EQ(spec->streams.at("cloud"), "/b");
  ASSERT_EQ(spec->edits.size(), 1u);
  const auto* line = std::get_if<edit::LineEdit>(&spec->edits[0].op);
  ASSERT_NE(line, nullptr);
  EXPECT_EQ(spec->edits[0].product, "map");
  EXPECT_DOUBLE_EQ(line->radius, 0.2);
  EXPECT_DOUBLE_EQ(line->to.y(), 2.0);
  EXPECT_EQ(spec->export_names(), std::vector<std::string>{"filtered"});
}

TEST_F(RunSpecTest, ABadEditIsAnErrorNamingTheEditAndTheKey) {
  const std::string path = project(R"([{"kind": "line", "product": "map", "value": "free",
    "radius": -1, "from": [0, 0], "to": [1, 2]}])");
  auto spec = open_project(path, lookup);
  ASSERT_FALSE(spec.ok());
  EXPECT_EQ(spec.error(), path + ": edits[0]: 'radius' must be >= 0.0 (is -1)");
}

TEST_F(RunSpecTest, AChangedInputIsAnErrorNamingIt) {
  std::string path = project("[]");
  auto spec = open_project(path, lookup);
  ASSERT_TRUE(spec.ok()) << spec.error();
  ASSERT_TRUE(save_project(*spec, path).ok());
  write("input.bin", "abd");
  spec = open_project(path, lookup);
  ASSERT_FALSE(spec.ok());
  EXPECT_NE(spec.error().find(path + ": input 'input.bin' has changed"), std::string::npos)
      << spec.error();
}

TEST_F(RunSpecTest, FormatsRoundTripAndOldProjectsLoadWithout) {
  std::string path = project("[]");  // written without "formats", as before they existed
  auto spec = open_project(path, lookup);
  ASSERT_TRUE(spec.ok()) << spec.error();
  EXPECT_TRUE(spec->formats.empty());
  spec->formats = {"tif", "filtered.las"};
  ASSERT_TRUE(save_project(*spec, path).ok());
  spec = open_project(path, lookup);
  ASSERT_TRUE(spec.ok()) << spec.error();
  EXPECT_EQ(spec->formats, (std::vector<std::string>{"tif", "filtered.las"}));
  EXPECT_EQ(check_formats({"tiff"}, spec->export_names()).error(),
            "--formats 'tiff': unknown format 'tiff' (did you mean 'tif'?) (valid: pcd, ply, las, "
            "bag, pgm, tif, tum, csv, geojson)");
  write("p.json", R"({"agrimap_project": 1, "inputs": [{"path": "input.bin"}],
      "pipeline": {"id": "p"}, "formats": "tif"})");
  EXPECT_EQ(open_project(path, lookup).error(), path + ": 'formats' must be a list of strings");
}

TEST_F(RunSpecTest, ParametersResolveDefaultsThenValuesThenSets) {
  RunSpec spec;
  spec.pipeline = def();
  auto v = resolve_params(spec);
  ASSERT_TRUE(v.ok()) << v.error();
  EXPECT_EQ(std::get<double>(v->at("voxel")), 0.1);
  spec.values["voxel"] = 0.5;
  EXPECT_EQ(std::get<double>(resolve_params(spec)->at("voxel")), 0.5);
  spec.sets = {"voxel=0.25"};
  EXPECT_EQ(std::get<double>(resolve_params(spec)->at("voxel")), 0.25);
  spec.sets = {"voxel=abc"};
  EXPECT_EQ(resolve_params(spec).error(), "--set voxel: parameter 'voxel': 'abc' is not a number");
  spec.sets = {"nope=1"};
  EXPECT_EQ(resolve_params(spec).error(), "--set nope: unknown parameter for pipeline 'p'");
  spec.sets = {"voxel=2"};  // parses, then fails the range check with every other value
  EXPECT_EQ(resolve_params(spec).error(), "parameter 'voxel': must be at most 1");
  spec.sets.clear();
  spec.values["voxel"] = 3.0;
  EXPECT_EQ(resolve_params(spec).error(), "parameter 'voxel': must be at most 1");
}

TEST_F(RunSpecTest, SavedProjectKeepsEditsStreamsAndHashesTheInput) {
  auto spec = open_project(project(R"([{"kind": "stroke", "product": "map", "value": "occupied",
    "radius": 0.1, "points": [[1, 1], [2, 1]]}])"),
                           lookup);
  ASSERT_TRUE(spec.ok()) << spec.error();
  fs::create_directories(dir_ / "sub");
  const std::string saved = (dir_ / "sub" / "q.json").string();
  ASSERT_TRUE(save_project(*spec, saved).ok());
  auto back = pipeline::load_project(saved, lookup);
  ASSERT_TRUE(back.ok()) << back.error();
  EXPECT_EQ(back->inputs[0].path, "../input.bin");
  EXPECT_EQ(back->inputs[0].hash, *pipeline::file_hash_text((dir_ / "input.bin").string()));
  EXPECT_EQ(back->inputs[0].hash.rfind("xxh3:", 0), 0u);
  EXPECT_EQ(back->streams.at("cloud"), "/b");
  ASSERT_EQ(back->edits.size(), 1u);
  auto reopened = open_project(saved, lookup);
  ASSERT_TRUE(reopened.ok()) << reopened.error();
  EXPECT_EQ(std::get<edit::StrokeEdit>(reopened->edits[0].op).points[1].x(), 2.0);
}

TEST_F(RunSpecTest, BindSourceHonoursTheStreamChoice) {
  io::Ros1BagContent content;
  for (const auto& [topic, n] : {std::pair<std::string, int>{"/a", 3}, {"/b", 5}}) {
    auto cloud = std::make_shared<Cloud>();
    for (int i = 0; i < n; ++i) {
      PointXYZIRT p;
      p.x = static_cast<float>(i);
      cloud->push_back(p);
    }
    content.clouds[topic].push_back({1.0, "lidar", cloud, {"x", "y", "z"}});
  }
  const std::string bag = (dir_ / "two.bag").string();
  ASSERT_TRUE(io::write_ros1_bag(bag, content).ok());
  auto dataset = io::open_dataset(bag);
  ASSERT_TRUE(dataset.ok()) << dataset.error();
  pipeline::Context ctx;
  const auto points = [&](const std::map<std::string, std::string>& streams) -> std::size_t {
    auto source = bind_source(*def(), *dataset, streams);
    if (!source.ok()) return 0;
    auto frame = (*source)->load(0, ctx);
    return frame.ok() ? frame->at("cloud").get<PointCloudFrame>()->cloud->size() : 0;
  };
  EXPECT_EQ(points({}), 3u);  // the first of its type
  EXPECT_EQ(points({{"cloud", "/b"}}), 5u);
  EXPECT_FALSE(bind_source(*def(), *dataset, {{"cloud", "/nope"}}).ok());
  auto none = bind_source(*def(), nullptr, {});
  ASSERT_FALSE(none.ok());
  EXPECT_EQ(none.error(), "pipeline 'p' needs an input file");
}

TEST_F(RunSpecTest, APresetSitsBetweenTheDefaultsAndTheProjectsValues) {
  pipeline::Preset fine;
  fine.name = "fine";
  fine.pipeline_id = "p";
  fine.values = {{"voxel", 0.02}};
  const PresetLookup presets = [&](const std::string& id, const std::string& name) {
    return id == "p" && name == "fine" ? &fine : nullptr;
  };
  write("input.bin", "abc");
  const std::string with_preset = write("q.json", R"({"agrimap_project": 1,
    "inputs": [{"path": "input.bin"}], "pipeline": {"id": "p"}, "preset": "fine"})");
  auto spec = open_project(with_preset, lookup, presets);
  ASSERT_TRUE(spec.ok()) << spec.error();
  ASSERT_TRUE(spec->preset.has_value());
  EXPECT_EQ(std::get<double>(resolve_params(*spec)->at("voxel")), 0.02);
  spec->sets = {"voxel=0.3"};  // --set wins over the preset
  EXPECT_EQ(std::get<double>(resolve_params(*spec)->at("voxel")), 0.3);
  // Saved: the preset's name and only what differs from it.
  spec->sets.clear();
  spec->values = *resolve_params(*spec);
  EXPECT_TRUE(to_project(*spec, "").parameters.empty());
  spec->values["voxel"] = 0.7;
  const pipeline::Project saved = to_project(*spec, "");
  EXPECT_EQ(saved.preset, "fine");
  EXPECT_EQ(saved.parameters, (pipeline::ParamValues{{"voxel", 0.7}}));
  // A project naming a preset that is not installed, and a --preset that does not exist.
  EXPECT_EQ(open_project(with_preset, lookup).error(),
            with_preset + ": preset 'fine' of pipeline 'p' is not installed");
  EXPECT_EQ(choose_preset(*spec, "coarse", {&fine}).error(),
            "--preset: pipeline 'p' has no preset 'coarse' (installed: fine)");
  EXPECT_EQ(choose_preset(*spec, "fnie", {&fine}).error(),
            "--preset: pipeline 'p' has no preset 'fnie' (did you mean 'fine'?) (installed: fine)");
}

TEST(RunSpecChecks, TyposInExportsAndParametersAreFoundBeforeARun) {
  auto d = std::make_shared<pipeline::PipelineDef>(*def());
  pipeline::StepDef step;
  step.id = "filter";
  step.outputs = {"filtered", "map"};
  d->steps.push_back(step);
  RunSpec spec;
  spec.pipeline = d;
  EXPECT_TRUE(check_exports(spec).ok());  // the pipeline's own
  spec.exports = {"map", "cloud"};        // a step's product and the input
  EXPECT_TRUE(check_exports(spec).ok());
  spec.exports = {"filtered", "mapp"};
  EXPECT_EQ(check_exports(spec).error(),
            "export 'mapp': pipeline 'p' makes no such product (did you mean 'map'?) (its "
            "exports: filtered)");
  spec.sets = {"voxle=0.2"};
  EXPECT_EQ(resolve_params(spec).error(),
            "--set voxle: unknown parameter for pipeline 'p' (did you mean 'voxel'?)");
}

}  // namespace
}  // namespace agrimap::run
