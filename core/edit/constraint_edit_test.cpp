#include "edit/constraint_edit.h"

#include <gtest/gtest.h>

#include "edit/apply_edits.h"
#include "edit/edit_json.h"
#include "edit/edit_stack.h"

namespace agrimap::edit {
namespace {

PoseConstraintEdit add(double node, double submap, Pose2 guess) {
  PoseConstraintEdit e;
  e.node_stamp = node;
  e.submap_stamp = submap;
  e.guess = guess;
  return e;
}
PoseConstraintEdit remove(double node, double submap) {
  PoseConstraintEdit e = add(node, submap, {});
  e.kind = PoseConstraintEdit::Kind::kRemove;
  return e;
}

std::string err(const std::string& text) {
  auto e = parse_edit(text, "p.json: edits[0]: ");
  return e.ok() ? "" : e.error();
}

// Three nodes at 10, 20, 30 s, two submaps starting at 10 and 20 s, one automatic closure of
// node 30 s onto the submap of 10 s.
pipeline::ProductMap graph_products() {
  PoseGraph2D g;
  g.nodes = {{10.0, {}, {0}}, {20.0, {}, {0, 1}}, {30.0, {}, {1}}};
  g.submaps = {{10.0, {}}, {20.0, {}}};
  g.links.push_back({2, 0, 0.61});
  return {{"loop_closures", pipeline::Product::make(std::move(g), 1)}};
}

TEST(ConstraintEdit, RoundTripsBitForBitInTheDocumentedForm) {
  const double awkward = 0.1 + 0.2;
  Edit a{"loop_closures", add(1.5e9 + awkward, 12.25, {awkward, -1.0 / 3.0, M_PI / 7})};
  std::get<PoseConstraintEdit>(a.op).refine = false;
  EXPECT_EQ(edit_to_text(a),
            R"({"guess":[0.30000000000000004,-0.3333333333333333,0.4487989505128276],)"
            R"("kind":"add_constraint","node_stamp":1500000000.3,"product":"loop_closures",)"
            R"("refine":false,"submap_stamp":12.25})");
  const Edit r{"loop_closures", remove(-2.0, 3.0)};
  for (const Edit& e : {a, r}) {
    auto back = parse_edit(edit_to_text(e), "");
    ASSERT_TRUE(back.ok()) << back.error();
    EXPECT_EQ(edit_to_text(*back), edit_to_text(e));
  }
  const auto parsed = parse_edit(edit_to_text(a), "");
  ASSERT_TRUE(parsed.ok());
  const auto& c = std::get<PoseConstraintEdit>(parsed->op);
  EXPECT_EQ(c.guess.x, awkward);
  EXPECT_FALSE(c.refine);
  EXPECT_STREQ(kind_name(r.op), "remove_constraint");
}

TEST(ConstraintEdit, BadJsonIsRefusedNamingTheKey) {
  const std::string head = R"({"kind":"add_constraint","product":"loop_closures",)";
  EXPECT_EQ(err(head + R"("node_stamp":1,"submap_stamp":2})"), "p.json: edits[0]: missing 'guess'");
  EXPECT_EQ(err(head + R"("node_stamp":1,"submap_stamp":2,"guess":[1,2]})"),
            "p.json: edits[0]: 'guess' must be a list of 3 finite numbers");
  EXPECT_EQ(err(head + R"("node_stamp":"1","submap_stamp":2,"guess":[1,2,3]})"),
            "p.json: edits[0]: 'node_stamp' must be a number");
  EXPECT_EQ(err(head + R"("node_stamp":1,"submap_stamp":2,"guess":[1,2,4]})"),
            "p.json: edits[0]: 'guess' yaw must be in [-pi, pi] rad");
  EXPECT_EQ(err(R"({"kind":"remove_constraint","product":"loop_closures","node_stamp":1,)"
                R"("submap_stamp":2,"guess":[0,0,0]})"),
            "p.json: edits[0]: unknown key 'guess'");
}

TEST(ConstraintEdit, TheProductHoldsOnlyConstraintEditsKeyedByTheirText) {
  const std::vector<Edit> none = {{"map", LineEdit{{0, 0}, {1, 1}, 0.1, CellValue::kFree}}};
  EXPECT_TRUE(pose_graph_edits_product(none).empty());
  std::vector<Edit> edits = none;
  edits.push_back({"loop_closures", add(30, 10, {0.1, 0, 0})});
  edits.push_back({"loop_closures", remove(30, 10)});
  const auto p = pose_graph_edits_product(edits);
  ASSERT_NE(p.get<PoseGraphEdits>(), nullptr);
  EXPECT_EQ(p.get<PoseGraphEdits>()->edits.size(), 2u);
  EXPECT_EQ(pose_graph_edits_product(edits).key(), p.key());
  std::get<PoseConstraintEdit>(edits[1].op).node_stamp = 30.5;
  EXPECT_NE(pose_graph_edits_product(edits).key(), p.key());
}

TEST(ConstraintEdit, CheckedByStampsAgainstTheRunsGraph) {
  const auto products = graph_products();
  const std::vector<Edit> edits = {
      {"loop_closures", add(30.00001, 10, {})},  // within the stamp tolerance
      {"loop_closures", remove(30, 10)},
      {"loop_closures", add(31, 10, {})},
      {"loop_closures", remove(20, 10)},
      {"map", remove(30, 10)}};
  pipeline::ProductMap copy = products;
  const auto o = apply_edits(copy, edits);
  ASSERT_EQ(o.size(), 5u);
  EXPECT_TRUE(o[0].applied);
  EXPECT_TRUE(o[1].applied);
  EXPECT_EQ(outcome_message(o[2]),
            "edit 3 (add_constraint on 'loop_closures'): does not apply: no node at 31.0 s");
  EXPECT_EQ(o[3].problem, "no automatic loop closure between these poses");
  EXPECT_EQ(o[4].problem, "the run made no product 'map'");
  EditStack stack;
  stack.rebase(products);
  EXPECT_TRUE(stack.push(edits[1]).ok());
  EXPECT_FALSE(stack.push(edits[2]).ok());  // refused, the stack unchanged
  EXPECT_EQ(stack.edits().size(), 1u);
  EXPECT_TRUE(stack.undo());
  EXPECT_TRUE(stack.edits().empty());
}

}  // namespace
}  // namespace agrimap::edit
