// Internal to agrimap_edit: strict reading of one edit's JSON object (edit_json.cpp and
// lane_edit_json.cpp), every error prefixed by the edit's place in the project.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "edit/grid_edit.h"
#include "model/expected.h"

namespace agrimap::edit::detail {

using nlohmann::json;

inline json point_json(const Eigen::Vector2d& p) { return json::array({p.x(), p.y()}); }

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
  // A list of exactly `n` finite numbers, e.g. a pose [x, y, yaw].
  Expected<std::vector<double>> numbers(const std::string& key, std::size_t n) const {
    if (!j_.contains(key)) return missing(key);
    const json& v = j_[key];
    std::vector<double> out;
    for (std::size_t i = 0; v.is_array() && i < v.size(); ++i) {
      if (v[i].is_number() && std::isfinite(v[i].get<double>())) out.push_back(v[i].get<double>());
    }
    if (!v.is_array() || v.size() != n || out.size() != n) {
      return Error{where_ + "'" + key + "' must be a list of " + std::to_string(n) +
                   " finite numbers"};
    }
    return out;
  }
  const std::string& where() const { return where_; }
  bool has(const std::string& key) const { return j_.contains(key); }
  Expected<bool> flag(const std::string& key) const {
    if (!j_.contains(key)) return missing(key);
    if (!j_[key].is_boolean()) return Error{where_ + "'" + key + "' must be true or false"};
    return j_[key].get<bool>();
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

// The lane edit kinds (lane_edit_json.cpp): nullopt when `kind` is not one.
std::optional<Expected<EditOp>> lane_edit_from(const std::string& kind, const Reader& r);
void lane_edit_to(const LaneEdit& e, json& j);

}  // namespace agrimap::edit::detail
