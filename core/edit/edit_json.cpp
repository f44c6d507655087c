#include "edit/edit_json.h"

#include <limits>

#include "edit/constraint_edit.h"
#include "edit/json_reader.h"

namespace agrimap::edit {

using nlohmann::json;

namespace {

using detail::point_json;
using detail::Reader;

json points_json(const std::vector<Eigen::Vector2d>& pts) {
  json a = json::array();
  for (const auto& p : pts) a.push_back(point_json(p));
  return a;
}

Expected<EditOp> stroke_from(const Reader& r) {
  if (auto s = r.only({"kind", "product", "value", "radius", "points"}); !s.ok()) {
    return Error{s.error()};
  }
  StrokeEdit e;
  AGRIMAP_EDIT_TRY(e.value, r.value());
  AGRIMAP_EDIT_TRY(e.radius, r.number("radius", 0.0, true));
  AGRIMAP_EDIT_TRY(e.points, r.points("points", 1));
  return EditOp(std::move(e));
}

Expected<EditOp> line_from(const Reader& r) {
  if (auto s = r.only({"kind", "product", "value", "radius", "from", "to"}); !s.ok()) {
    return Error{s.error()};
  }
  LineEdit e;
  AGRIMAP_EDIT_TRY(e.value, r.value());
  AGRIMAP_EDIT_TRY(e.radius, r.number("radius", 0.0, true));
  AGRIMAP_EDIT_TRY(e.from, r.point("from"));
  AGRIMAP_EDIT_TRY(e.to, r.point("to"));
  return EditOp(std::move(e));
}

Expected<EditOp> gaps_from(const Reader& r, const json& j) {
  if (auto s = r.only({"kind", "product", "polygon", "max_gap", "direction"}); !s.ok()) {
    return Error{s.error()};
  }
  RowGapEdit e;
  AGRIMAP_EDIT_TRY(e.polygon, r.points("polygon", 3));
  AGRIMAP_EDIT_TRY(e.max_gap, r.number("max_gap", 0.0, false));
  if (j.contains("direction")) {
    double d = 0.0;
    AGRIMAP_EDIT_TRY(d, r.number("direction", -std::numeric_limits<double>::infinity(), true));
    e.direction = d;
  }
  return EditOp(std::move(e));
}

}  // namespace

json edit_to_json(const Edit& e) {
  json j = {{"kind", kind_name(e.op)}, {"product", e.product}};
  if (const auto* s = std::get_if<StrokeEdit>(&e.op)) {
    j["value"] = value_name(s->value);
    j["radius"] = s->radius;
    j["points"] = points_json(s->points);
  } else if (const auto* l = std::get_if<LineEdit>(&e.op)) {
    j["value"] = value_name(l->value);
    j["radius"] = l->radius;
    j["from"] = point_json(l->from);
    j["to"] = point_json(l->to);
  } else if (const auto* lane = std::get_if<LaneEdit>(&e.op)) {
    detail::lane_edit_to(*lane, j);
  } else if (const auto* c = std::get_if<PoseConstraintEdit>(&e.op)) {
    detail::constraint_edit_to(*c, j);
  } else {
    const auto& g = std::get<RowGapEdit>(e.op);
    j["polygon"] = points_json(g.polygon);
    j["max_gap"] = g.max_gap;
    if (g.direction) j["direction"] = *g.direction;
  }
  return j;
}

Expected<Edit> edit_from_json(const json& j, const std::string& where) {
  if (!j.is_object()) return Error{where + "an edit must be a JSON object"};
  const Reader r(j, where);
  auto kind = r.text("kind");
  if (!kind.ok()) return Error{kind.error()};
  auto product = r.text("product");
  Expected<EditOp> op = Error{where + "unknown kind '" + *kind +
                              "' (use stroke, line, close_row_gaps, lane_move_node, lane_add_node, "
                              "lane_delete_node, lane_add_edge, lane_delete_edge, lane_split_edge, "
                              "lane_block_edge, lane_edge_cost, lane_route, add_constraint or "
                              "remove_constraint)"};
  if (*kind == "stroke") {
    op = stroke_from(r);
  } else if (*kind == "line") {
    op = line_from(r);
  } else if (*kind == "close_row_gaps") {
    op = gaps_from(r, j);
  } else if (auto lane = detail::lane_edit_from(*kind, r)) {
    op = std::move(*lane);
  } else if (auto c = detail::constraint_edit_from(*kind, r)) {
    op = std::move(*c);
  }
  if (!op.ok()) return Error{op.error()};
  if (!product.ok()) return Error{product.error()};
  return Edit{*product, std::move(*op)};
}

std::string edit_to_text(const Edit& e) { return edit_to_json(e).dump(); }

Expected<Edit> parse_edit(const std::string& text, const std::string& where) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::parse_error& e) {
    return Error{where + "not valid JSON (" + std::string(e.what()) + ")"};
  }
  return edit_from_json(j, where);
}

Expected<std::vector<Edit>> project_edits(const pipeline::Project& project) {
  std::vector<Edit> out;
  for (std::size_t i = 0; i < project.edits.size(); ++i) {
    auto e = parse_edit(project.edits[i], project.file + ": edits[" + std::to_string(i) + "]: ");
    if (!e.ok()) return Error{e.error()};
    out.push_back(std::move(*e));
  }
  return out;
}

void set_project_edits(pipeline::Project& project, const std::vector<Edit>& edits) {
  project.edits.clear();
  for (const auto& e : edits) project.edits.push_back(edit_to_text(e));
}

}  // namespace agrimap::edit
