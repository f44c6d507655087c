#include "pipeline/project.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "pipeline/hash.h"

namespace agrimap::pipeline {
namespace {

struct Cfg {
  double voxel = 0.1;  // [m]
  Roi roi;
};

std::shared_ptr<const PipelineDef> def() {
  auto t = std::make_shared<ParamTable<Cfg>>();
  t->param("voxel", "Voxel").range(0.0, 1.0).unit("m").bind(&Cfg::voxel);
  t->param("roi", "ROI").unit("m").bind(&Cfg::roi);
  PipelineBuilder<Cfg> b("p", "P", t);
  b.step(StepDef::per_frame("s", "S"), [](const Cfg&, StepIO&, Context&) { return Status(); });
  return b.build();
}

auto lookup = [](const std::string& id) { return id == "p" ? def() : nullptr; };

std::string err(const std::string& text) {
  auto p = parse_project(text, "x.json", lookup);
  return p.ok() ? "" : p.error();
}

TEST(Project, RoundTripsThroughText) {
  Project p;
  p.file = "/tmp/a/b.json";
  p.inputs = {{"data/cloud.pcd", "xxh3:0123456789abcdef"}};
  p.streams = {{"cloud", "/points"}};
  p.pipeline_id = "p";
  p.pipeline_version = 1;
  Roi r;
  r.min_z = 0.5;
  p.parameters = {{"voxel", 0.25}, {"roi", r}};
  p.exports = {"filtered"};
  auto back = parse_project(project_to_text(p), p.file, lookup);
  ASSERT_TRUE(back.ok()) << back.error();
  EXPECT_EQ(back->inputs[0].path, "data/cloud.pcd");
  EXPECT_EQ(back->inputs[0].hash, "xxh3:0123456789abcdef");
  EXPECT_EQ(back->streams.at("cloud"), "/points");
  EXPECT_EQ(back->parameters, p.parameters);
  EXPECT_EQ(back->exports, p.exports);
  EXPECT_EQ(back->resolve(0), "/tmp/a/data/cloud.pcd");
}

TEST(Project, ErrorsNameTheKeyAtFault) {
  const std::string head = R"({"agrimap_project": 1, "pipeline": {"id": "p"}, )";
  EXPECT_EQ(err(head + R"("colour": 1})"), "x.json: unknown key 'colour'");
  EXPECT_EQ(err(head + R"("parameters": {"vox": 1}})"),
            "x.json: parameter 'vox' is unknown or unused in pipeline 'p'");
  EXPECT_EQ(err(head + R"("parameters": {"voxel": "big"}})"),
            "x.json: parameter 'voxel': expected a number");
  EXPECT_EQ(err(head + R"("parameters": {"voxel": 5}})"),
            "x.json: parameter 'voxel': must be at most 1 m");
  EXPECT_EQ(err(head + R"("parameters": {"roi": {"min_q": 1}}})"),
            "x.json: parameter 'roi': unknown ROI field 'min_q'");
  EXPECT_EQ(err(R"({"agrimap_project": 9, "pipeline": {"id": "p"}})"),
            "x.json: schema version 9 is not supported (1 is)");
  EXPECT_EQ(err(R"({"agrimap_project": 1, "pipeline": {"id": "q"}})"),
            "x.json: pipeline 'q' is not installed");
  EXPECT_NE(err("{\"agrimap_project\": 1, ").find("not valid JSON"), std::string::npos);
  EXPECT_EQ(err(R"({"agrimap_project": 1, "pipeline": {"id": "p", "version": 7}})"),
            "x.json: pipeline 'p' is version 1, the project was made with version 7");
}

TEST(Project, ReportsMovedAndChangedInputsByName) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("agrimap_project_" + std::to_string(getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "a.pcd") << "content";
  const auto h = hash_file((dir / "a.pcd").string());
  ASSERT_TRUE(h.ok());
  Project p;
  p.file = (dir / "p.json").string();
  p.inputs = {{"a.pcd", "xxh3:" + to_hex(*h)}, {"gone.pcd", ""}};
  auto problems = check_inputs(p);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_NE(problems[0].find("'gone.pcd' is missing"), std::string::npos);
  std::ofstream(dir / "a.pcd") << "changed";
  problems = check_inputs(p);
  ASSERT_EQ(problems.size(), 2u);
  EXPECT_NE(problems[0].find("'a.pcd' has changed"), std::string::npos);
  fs::remove_all(dir);
}

TEST(Project, EditsMustBeObjectsWithAKind) {
  const std::string head = R"({"agrimap_project": 1, "pipeline": {"id": "p"}, )";
  EXPECT_EQ(err(head + R"("edits": {}})"), "x.json: 'edits' must be a list");
  EXPECT_EQ(err(head + R"("edits": [{"kind": "line"}, 3]})"),
            "x.json: edits[1] must be an object with a 'kind'");
  auto p =
      parse_project(head + R"("edits": [{"kind": "line", "product": "map"}]})", "x.json", lookup);
  ASSERT_TRUE(p.ok()) << p.error();
  ASSERT_EQ(p->edits.size(), 1u);
  EXPECT_EQ(p->edits[0], R"({"kind":"line","product":"map"})");
}

TEST(Project, SavesAtomicallyAndReadsBack) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("agrimap_save_" + std::to_string(getpid()));
  fs::create_directories(dir);
  Project p;
  p.pipeline_id = "p";
  p.inputs = {{"in.pcd", ""}};
  p.edits = {R"({"kind":"line","product":"map"})"};
  const std::string path = (dir / "s.json").string();
  ASSERT_TRUE(save_project(p, path).ok());
  auto back = load_project(path, lookup);
  ASSERT_TRUE(back.ok()) << back.error();
  EXPECT_EQ(back->edits, p.edits);
  EXPECT_EQ(back->file, path);
  EXPECT_EQ(project_to_text(*back), project_to_text(p));
  const auto bad = save_project(p, (dir / "no_such_dir" / "s.json").string());
  EXPECT_FALSE(bad.ok());
  fs::remove_all(dir);
}

TEST(Project, InputPathsAreRelativeToTheProject) {
  EXPECT_EQ(project_input_path("/data/field/a.bag", "/data/field/p.json"), "a.bag");
  EXPECT_EQ(project_input_path("/data/field/bags/a.bag", "/data/field/p.json"), "bags/a.bag");
  EXPECT_EQ(project_input_path("/data/bags/a.bag", "/data/projects/p.json"), "../bags/a.bag");
  // Nothing in common but the root: absolute.
  EXPECT_EQ(project_input_path("/mnt/usb/a.bag", "/home/me/p.json"), "/mnt/usb/a.bag");
  EXPECT_EQ(project_input_path("/a.bag", "/p.json"), "/a.bag");
}

}  // namespace
}  // namespace agrimap::pipeline
