#include "edit/edit_json.h"

#include <gtest/gtest.h>

namespace agrimap::edit {
namespace {

std::string err(const std::string& text) {
  auto e = parse_edit(text, "p.json: edits[0]: ");
  return e.ok() ? "" : e.error();
}

TEST(EditJson, RoundTripsEveryKindBitForBit) {
  const double awkward = 0.1 + 0.2;  // 0.30000000000000004
  const std::vector<Edit> edits = {
      {"map", StrokeEdit{{{awkward, -1.0 / 3.0}, {2.5, 1e-17}}, 0.15, CellValue::kFree}},
      {"map", LineEdit{{1.0, 2.0}, {-3.0, awkward}, 0.0, CellValue::kUnknown}},
      {"submap", RowGapEdit{{{0, 0}, {4, 0}, {4, 0.5}, {0, 0.5}}, 0.35, std::nullopt}},
      {"map", RowGapEdit{{{0, 0}, {4, 0}, {4, 0.5}}, awkward, M_PI / 7}}};
  for (const auto& e : edits) {
    const std::string text = edit_to_text(e);
    auto back = parse_edit(text, "");
    ASSERT_TRUE(back.ok()) << back.error();
    EXPECT_EQ(edit_to_text(*back), text);
    EXPECT_EQ(back->product, e.product);
    EXPECT_STREQ(kind_name(back->op), kind_name(e.op));
  }
  auto s = parse_edit(edit_to_text(edits[0]), "");
  const auto& st = std::get<StrokeEdit>(s->op);
  EXPECT_EQ(st.points[0].x(), awkward);  // exact, not near
  EXPECT_EQ(st.points[0].y(), -1.0 / 3.0);
  EXPECT_EQ(st.value, CellValue::kFree);
  auto g = parse_edit(edit_to_text(edits[3]), "");
  EXPECT_EQ(std::get<RowGapEdit>(g->op).direction, M_PI / 7);
  EXPECT_FALSE(std::get<RowGapEdit>(parse_edit(edit_to_text(edits[2]), "")->op).direction);
}

TEST(EditJson, WritesTheDocumentedForm) {
  const Edit e{"map", LineEdit{{1.0, 2.0}, {3.0, 4.5}, 0.25, CellValue::kOccupied}};
  EXPECT_EQ(edit_to_text(e),
            R"({"from":[1.0,2.0],"kind":"line","product":"map","radius":0.25,"to":[3.0,4.5],)"
            R"("value":"occupied"})");
}

TEST(EditJson, ErrorsNameTheEditAndTheKey) {
  const std::string stroke = R"({"kind": "stroke", "product": "map", "value": "occupied", )";
  EXPECT_EQ(err(stroke + R"("radius": 0.1, "points": [[0, 0]], "colour": 1})"),
            "p.json: edits[0]: unknown key 'colour'");
  EXPECT_EQ(err(stroke + R"("points": [[0, 0]]})"), "p.json: edits[0]: missing 'radius'");
  EXPECT_EQ(err(stroke + R"("radius": -0.1, "points": [[0, 0]]})"),
            "p.json: edits[0]: 'radius' must be >= 0.0 (is -0.1)");
  EXPECT_EQ(err(stroke + R"("radius": "big", "points": [[0, 0]]})"),
            "p.json: edits[0]: 'radius' must be a number");
  EXPECT_EQ(err(stroke + R"("radius": 0, "points": []})"),
            "p.json: edits[0]: 'points' needs at least 1 points");
  EXPECT_EQ(err(stroke + R"("radius": 0, "points": [[0, 0, 1]]})"),
            "p.json: edits[0]: 'points' must hold [x, y] pairs of numbers");
  EXPECT_EQ(err(R"({"kind": "stroke", "product": "map", "value": "full", "radius": 0,
                    "points": [[0, 0]]})"),
            "p.json: edits[0]: 'value' must be occupied, free or unknown (is 'full')");
  EXPECT_EQ(
      err(R"({"kind": "smudge", "product": "map"})"),
      "p.json: edits[0]: unknown kind 'smudge' (use stroke, line, close_row_gaps, lane_move_node, "
      "lane_add_node, lane_delete_node, lane_add_edge, lane_delete_edge, lane_split_edge, "
      "lane_block_edge, lane_edge_cost, lane_route, add_constraint or remove_constraint)");
  EXPECT_EQ(err(R"({"product": "map"})"), "p.json: edits[0]: missing 'kind'");
  EXPECT_EQ(err(R"({"kind": "line", "value": "free", "radius": 0, "from": [0, 0],
                    "to": [1, 1]})"),
            "p.json: edits[0]: missing 'product'");
  EXPECT_EQ(err(R"({"kind": "close_row_gaps", "product": "map",
                    "polygon": [[0, 0], [1, 0]], "max_gap": 0.5})"),
            "p.json: edits[0]: 'polygon' needs at least 3 points");
  EXPECT_EQ(err(R"({"kind": "close_row_gaps", "product": "map",
                    "polygon": [[0, 0], [1, 0], [1, 1]], "max_gap": 0})"),
            "p.json: edits[0]: 'max_gap' must be > 0.0 (is 0)");
  EXPECT_EQ(err(R"({"kind": "close_row_gaps", "product": "map", "radius": 1,
                    "polygon": [[0, 0], [1, 0], [1, 1]], "max_gap": 1})"),
            "p.json: edits[0]: unknown key 'radius'");
  EXPECT_EQ(err("[1, 2]"), "p.json: edits[0]: an edit must be a JSON object");
  EXPECT_EQ(err("{").rfind("p.json: edits[0]: not valid JSON", 0), 0u);
}

TEST(EditJson, ProjectEditsNameTheFileAndPosition) {
  pipeline::Project p;
  p.file = "field.agrimap.json";
  const Edit good{"map", StrokeEdit{{{0, 0}}, 0.0, CellValue::kOccupied}};
  set_project_edits(p, {good, good});
  auto edits = project_edits(p);
  ASSERT_TRUE(edits.ok()) << edits.error();
  EXPECT_EQ(edits->size(), 2u);
  p.edits.push_back(R"({"kind": "line", "product": "map"})");
  edits = project_edits(p);
  ASSERT_FALSE(edits.ok());
  EXPECT_EQ(edits.error(), "field.agrimap.json: edits[2]: missing 'value'");
}

}  // namespace
}  // namespace agrimap::edit
