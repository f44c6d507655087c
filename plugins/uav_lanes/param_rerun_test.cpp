// The table declares every parameter once; each re-runs exactly the steps reading it and those
// downstream; bad inputs give clear messages.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "pipeline/session.h"
#include "pipeline/testing/param_rerun_check.h"
#include "test_scene.h"
#include "uav_lanes.h"

namespace agrimap::uav {
namespace {

using pipeline::MemoryFrameSource;
using pipeline::Product;
using pipeline::RunState;
using pipeline::Session;

std::shared_ptr<MemoryFrameSource> source_of(const PointCloudFrame& f) {
  return std::make_shared<MemoryFrameSource>(
      std::vector<MemoryFrameSource::Frame>{{0.0, {{"cloud", Product::make(f, 0)}}}});
}

std::shared_ptr<pipeline::FrameSource> small_orchard() {
  testing::Rows r;
  r.count = 4;
  r.length = 12.0;
  r.density = 200.0;
  return source_of(testing::row_cloud(r));
}

TEST(UavLanes, TableDeclaresEveryParameterOnceWithItsSteps) {
  const auto def = make_pipeline();
  EXPECT_EQ(def->declaration_errors, std::vector<std::string>{});
  EXPECT_EQ(def->params.size(), param_table()->specs().size());
  EXPECT_EQ(def->find_param("rigidness")->affects, (std::vector<std::string>{"ground"}));
  EXPECT_EQ(def->find_param("lane_width_max")->affects, (std::vector<std::string>{"structure"}));
}

TEST(UavLanes, EachParameterReRunsExactlyTheStepsReadingItAndThoseDownstream) {
  // The checker has no second value for a file name; start_goal_file is covered below.
  EXPECT_EQ(pipeline::testing::param_rerun_mismatches(make_pipeline(), small_orchard),
            std::vector<std::string>{"uav_lanes / start_goal_file: no other valid value to try"});
}

std::size_t execs(const Session& s, const std::string& id) {
  for (const auto& st : s.stats()) {
    if (st.id == id) return st.executions;
  }
  return 0;
}

TEST(UavLanes, StartGoalFileReRunsOnlyTheLanes) {
  const std::string path =
      (std::filesystem::temp_directory_path() / "uav_start_goal.geojson").string();
  std::ofstream(path) << R"({"type": "FeatureCollection", "features": [
    {"type": "Feature", "properties": {}, "geometry": {"type": "Point", "coordinates": [1.0, 0.5]}},
    {"type": "Feature", "properties": {}, "geometry": {"type": "Point", "coordinates": [1.0, 11.5]}}]})";
  Session s(make_pipeline(), small_orchard());
  ASSERT_EQ(s.run().state, RunState::kDone);
  ASSERT_TRUE(s.set_param("start_goal_file", path).empty());
  const auto out = s.rerun();
  ASSERT_EQ(out.state, RunState::kDone) << out.error;
  for (const char* id : {"ground", "grid", "structure", "topology"})
    EXPECT_EQ(execs(s, id), 1u) << id;
  EXPECT_EQ(execs(s, "lanes"), 2u);
  const auto* lanes = s.products().at("lanes").get<LaneGraph>();
  ASSERT_GT(lanes->node_count(), 10u);
  // Between the rows' ends the lane runs down the middle of the lane between rows 0 and 1;
  // beyond them it follows the graph to the nodes nearest the points, in the headland.
  for (const auto& n : lanes->nodes()) {
    if (n.position.y() > 1.0 && n.position.y() < 11.0) {
      EXPECT_NEAR(n.position.x(), 1.0, 0.2) << n.position.transpose();
    }
  }
}

TEST(UavLanes, RunsToLanesOnASmallOrchard) {
  Session s(make_pipeline(), small_orchard());
  const auto out = s.run();
  ASSERT_EQ(out.state, RunState::kDone) << out.error;
  const auto* lanes = s.products().at("lanes").get<LaneGraph>();
  ASSERT_NE(lanes, nullptr);
  EXPECT_GT(lanes->edge_count(), 10u);
  const auto* st = s.products().at("structure").get<StructureResult>();
  EXPECT_EQ(st->rows.size(), 4u);
}

std::string failure(const PointCloudFrame& f) {
  Session s(make_pipeline(), source_of(f));
  const auto out = s.run();
  EXPECT_EQ(out.state, RunState::kFailed);
  return out.error;
}

TEST(UavLanes, BadInputsGiveClearMessages) {
  PointCloudFrame one;
  auto c = std::make_shared<Cloud>();
  PointXYZIRT p{};
  c->push_back(p);
  one.cloud = c;
  EXPECT_NE(failure(one).find("grid map is empty or invalid"), std::string::npos) << failure(one);
  PointCloudFrame nan = one;
  auto cn = std::make_shared<Cloud>();
  p.x = NAN;
  cn->push_back(p);
  nan.cloud = cn;
  EXPECT_NE(failure(nan).find("no point has finite coordinates"), std::string::npos);
  testing::Rows flat;  // plants 0 m high: a flat field
  flat.height = 0.0;
  flat.length = 12.0;
  flat.density = 20.0;
  EXPECT_NE(failure(testing::row_cloud(flat)).find("no rows found"), std::string::npos);
}

}  // namespace
}  // namespace agrimap::uav
