#include "edit/edit_json.h"

#include <cmath>
#include <limits>
#include <set>

namespace agrimap::edit {

using nlohmann::json;

namespace {

json point_json(const Eigen::Vector2d& p) { return json::array({p.x(), p.y()}); }

json points_json(const std::vector<Eigen::Vector2d>& pts) {
  json a = json::array();
  for (const auto& p : pts) a.push_back(point_json(p));
  return a;
}

// Reads the fields of one edit object, every error prefixed by `where`.
class Reader {
 public:
  Reader(const json& j, std::string where) : j_(j), where_(std::move(where)) {}

  Status only(const std::set<std::string>& keys) const {
    for (auto it = j_.begin(); it != j_.end(); ++it) {
      if (!keys.count(it.key())) return Error{where_ + "unknown key '" + it.key() + "'"};
    }
    return {};
  }
  Expected<std::string> text(const std::string& key) const {
    if (!j_.contains(key)) return missing(key);
    if (!j_[key].is_string() || j_[key].get<std::string>().empty()) {
      return Error{where_ + "'" + key + "' must be a non-empty string"};
    }
    return j_[key].get<std::string>();
  }
  Expected<double> number(const std::string& key, double min, bool min_inclusive) const {
    if (!j_.contains(key)) return missing(key);
    const json& v = j_[key];
    if (!v.is_number()) return Error{where_ + "'" + key + "' must be a number"};
    const double d = v.get<double>();
    if (!std::isfinite(d)) return Error{where_ + "'" + key + "' must be finite"};
    if (d < min || (!min_inclusive && d == min)) {
      return Error{where_ + "'" + key + "' must be " + (min_inclusive ? ">= " : "> ") +
                   json(min).dump() + " (is " + v.dump() + ")"};
    }
    return d;
  }
  Expected<Eigen::Vector2d> point(const json& v, const std::string& key) const {
    if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number()) {
      return Error{where_ + "'" + key + "' must hold [x, y] pairs of numbers"};
    }
    const Eigen::Vector2d p(v[0].get<double>(), v[1].get<double>());
    if (!p.allFinite()) return Error{where_ + "'" + key + "' must hold finite numbers"};
    return p;
  }
  Expected<Eigen::Vector2d> point(const std::string& key) const {
    if (!j_.contains(key)) return missing(key);
    return point(j_[key], key);
  }
  Expected<std::vector<Eigen::Vector2d>> points(const std::string& key, std::size_t min) const {
    if (!j_.contains(key)) return missing(key);
    if (!j_[key].is_array()) return Error{where_ + "'" + key + "' must be a list of [x, y]"};
    std::vector<Eigen::Vector2d> out;
    for (const auto& e : j_[key]) {
      auto p = point(e, key);
      if (!p.ok()) return Error{p.error()};
      out.push_back(*p);
    }
    if (out.size() < min) {
      return Error{where_ + "'" + key + "' needs at least " + std::to_string(min) + " points"};
    }
    return out;
  }
  Expected<CellValue> value() const {
    auto name = text("value");
    if (!name.ok()) return Error{name.error()};
    if (auto v = parse_value_name(*name)) return *v;
    return Error{where_ + "'value' must be occupied, free or unknown (is '" + *name + "')"};
  }

 private:
  Error missing(const std::string& key) const { return Error{where_ + "missing '" + key + "'"}; }
  const json& j_;
  std::string where_;
};

// Unwraps an Expected into `out`, or returns its error from the enclosing function.
#define AGRIMAP_EDIT_TRY(out, expr)         \
  do {                                      \
    auto r_ = (expr);                       \
    if (!r_.ok()) return Error{r_.error()}; \
    out = std::move(*r_);                   \
  } while (false)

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

#undef AGRIMAP_EDIT_TRY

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
  Expected<EditOp> op =
      Error{where + "unknown kind '" + *kind + "' (use stroke, line or close_row_gaps)"};
  if (*kind == "stroke") {
    op = stroke_from(r);
  } else if (*kind == "line") {
    op = line_from(r);
  } else if (*kind == "close_row_gaps") {
    op = gaps_from(r, j);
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
