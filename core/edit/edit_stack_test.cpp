#include "edit/edit_stack.h"

#include <gtest/gtest.h>

#include "edit/apply_edits.h"
#include "model/trajectory.h"

namespace agrimap::edit {
namespace {

// A 10 x 10 free grid of 0.1 m cells with its corner at map (x0, y0).
OccupancyGrid grid(double x0 = 0.0, double y0 = 0.0) {
  GridGeometry g;
  g.width = g.height = 10;
  g.resolution = 0.1;
  g.origin = Pose2{x0, y0, 0.0};
  return OccupancyGrid::make(g, 0);
}

pipeline::ProductMap products(const OccupancyGrid& g, std::uint64_t key = 1) {
  pipeline::ProductMap m;
  m["map"] = pipeline::Product::make(g, key);
  m["path"] = pipeline::Product::make(Trajectory{}, 2);
  return m;
}

Edit dab(double x, double y, CellValue v = CellValue::kOccupied) {
  return {"map", StrokeEdit{{{x, y}}, 0.0, v}};
}

int occupied(const OccupancyGrid* g) {
  int n = 0;
  for (auto v : g->data) n += v == 100;
  return n;
}

TEST(EditStack, UndoAndRedo) {
  EditStack s;
  (void)s.rebase(products(grid()));
  EXPECT_EQ(s.grid("map"), nullptr);
  ASSERT_TRUE(s.push(dab(0.05, 0.05)).ok());
  auto second =
      s.push({"map", StrokeEdit{{{0.05, 0.95}, {0.95, 0.95}}, 0.0, CellValue::kOccupied}});
  ASSERT_TRUE(second.ok());
  EXPECT_EQ(second->changed, 10u);
  EXPECT_EQ(outcome_message(*second), "edit 2 (stroke on 'map'): 10 cells changed");
  EXPECT_EQ(occupied(s.grid("map")), 11);
  EXPECT_TRUE(s.undo());
  EXPECT_EQ(occupied(s.grid("map")), 1);
  EXPECT_EQ(s.edits().size(), 1u);
  EXPECT_TRUE(s.undo());
  EXPECT_EQ(occupied(s.grid("map")), 0);
  EXPECT_FALSE(s.undo());
  EXPECT_TRUE(s.redo());
  EXPECT_TRUE(s.redo());
  EXPECT_FALSE(s.redo());
  EXPECT_EQ(occupied(s.grid("map")), 11);
  // A new edit after an undo drops the redo history.
  EXPECT_TRUE(s.undo());
  ASSERT_TRUE(s.push(dab(0.55, 0.55)).ok());
  EXPECT_FALSE(s.can_redo());
  EXPECT_EQ(occupied(s.grid("map")), 2);
  // The product the run made is untouched.
  EXPECT_EQ(occupied(s.base().at("map").get<OccupancyGrid>()), 0);
}

TEST(EditStack, UndoRestoresOverlappingEdits) {
  EditStack s;
  (void)s.rebase(products(grid()));
  ASSERT_TRUE(
      s.push({"map", StrokeEdit{{{0.0, 0.55}, {1.0, 0.55}}, 0.1, CellValue::kOccupied}}).ok());
  ASSERT_TRUE(s.push({"map", LineEdit{{0.55, 0.0}, {0.55, 1.0}, 0.0, CellValue::kUnknown}}).ok());
  const OccupancyGrid* g = s.grid("map");
  EXPECT_EQ(g->at(5, 5), -1);
  EXPECT_EQ(g->at(4, 5), 100);
  EXPECT_TRUE(s.undo());
  EXPECT_EQ(g->at(5, 5), 100);
  EXPECT_EQ(g->at(5, 0), 0);
}

TEST(EditStack, RefusesEditsThatDoNotApply) {
  EditStack s;
  (void)s.rebase(products(grid()));
  auto r = s.push({"mapp", StrokeEdit{{{0, 0}}, 0.0, CellValue::kFree}});
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error(), "edit 1 (stroke on 'mapp'): does not apply: the run made no product 'mapp'");
  r = s.push({"path", StrokeEdit{{{0, 0}}, 0.0, CellValue::kFree}});
  EXPECT_EQ(r.error(),
            "edit 1 (stroke on 'path'): does not apply: product 'path' is a agrimap::Trajectory, "
            "not an occupancy grid");
  r = s.push(dab(5.0, 5.0));
  EXPECT_EQ(r.error(), "edit 1 (stroke on 'map'): does not apply: it lies outside the grid 'map'");
  EXPECT_FALSE(s.can_undo());
  EXPECT_TRUE(s.edits().empty());
}

TEST(EditStack, EditsFollowTheGroundAcrossARerun) {
  EditStack s;
  (void)s.rebase(products(grid()));
  ASSERT_TRUE(s.push(dab(0.75, 0.35)).ok());
  EXPECT_EQ(s.grid("map")->at(7, 3), 100);
  // The re-run's grid starts 0.3 m further left and 0.2 m lower: same ground, other cell.
  auto outcomes = s.rebase(products(grid(0.3, 0.2), 5));
  ASSERT_EQ(outcomes.size(), 1u);
  EXPECT_TRUE(outcomes[0].applied);
  EXPECT_EQ(s.grid("map")->at(4, 1), 100);
  EXPECT_EQ(occupied(s.grid("map")), 1);
  // A re-run whose grid no longer holds the edit says so and keeps the edit.
  outcomes = s.rebase(products(grid(2.0, 2.0), 6));
  ASSERT_EQ(outcomes.size(), 1u);
  EXPECT_FALSE(outcomes[0].applied);
  EXPECT_EQ(s.edits().size(), 1u);
  EXPECT_TRUE(s.undo());  // undoing an edit that changed nothing is harmless
  EXPECT_TRUE(s.redo());
}

TEST(EditStack, ResetLoadsAProjectsEdits) {
  EditStack s;
  (void)s.rebase(products(grid()));
  const auto outcomes = s.reset({dab(0.05, 0.05), dab(0.15, 0.05), dab(9.0, 9.0)});
  ASSERT_EQ(outcomes.size(), 3u);
  EXPECT_TRUE(outcomes[0].applied && outcomes[1].applied);
  EXPECT_FALSE(outcomes[2].applied);
  EXPECT_EQ(occupied(s.grid("map")), 2);
  EXPECT_EQ(s.done(), 3u);
}

TEST(ApplyEdits, ReplacesTheEditedProductsDeterministically) {
  const std::vector<Edit> edits = {
      dab(0.05, 0.05),
      {"map", RowGapEdit{{{0, 0}, {1, 0}, {1, 0.1}, {0, 0.1}}, 0.5, 0.0}},
      {"path", StrokeEdit{{{0, 0}}, 0.0, CellValue::kFree}},
      dab(0.95, 0.05)};
  pipeline::ProductMap a = products(grid()), b = products(grid());
  const auto oa = apply_edits(a, edits);
  const auto ob = apply_edits(b, edits);
  ASSERT_EQ(oa.size(), 4u);
  // The gap fill ran before the second dab: only one occupied end, nothing to close yet.
  EXPECT_TRUE(oa[1].applied);
  EXPECT_EQ(oa[1].changed, 0u);
  EXPECT_FALSE(oa[2].applied);
  EXPECT_EQ(outcome_message(oa[2]),
            "edit 3 (stroke on 'path'): does not apply: product 'path' is a agrimap::Trajectory, "
            "not an occupancy grid");
  const auto* ga = a.at("map").get<OccupancyGrid>();
  EXPECT_EQ(occupied(ga), 2);
  EXPECT_EQ(ga->data, b.at("map").get<OccupancyGrid>()->data);
  EXPECT_EQ(a.at("map").key(), b.at("map").key());
  EXPECT_NE(a.at("map").key(), 1u);
  EXPECT_EQ(a.at("path").key(), 2u);  // not edited: the same product
  // Another list of edits gives another key.
  pipeline::ProductMap c = products(grid());
  (void)apply_edits(c, {dab(0.05, 0.05)});
  EXPECT_NE(c.at("map").key(), a.at("map").key());
}

}  // namespace
}  // namespace agrimap::edit
