// The lane-graph edits' JSON (the keys are listed in edit_json.h).
#include <set>

#include "edit/json_reader.h"

namespace agrimap::edit::detail {

namespace {

// Reads the keys every lane edit of `kind` has besides kind, product and tolerance.
struct LaneReader {
  const Reader& r;

  Status only(std::set<std::string> keys) const {
    keys.insert({"kind", "product", "tolerance"});
    return r.only(keys);
  }
  Expected<EditOp> read(const std::string& kind) const {
    LaneOp op;
    if (kind == "lane_move_node") {
      LaneMoveNode m;
      if (auto s = only({"at", "to"}); !s.ok()) return Error{s.error()};
      AGRIMAP_EDIT_TRY(m.at, r.point("at"));
      AGRIMAP_EDIT_TRY(m.to, r.point("to"));
      op = m;
    } else if (kind == "lane_add_node" || kind == "lane_delete_node") {
      Eigen::Vector2d at;
      if (auto s = only({"at"}); !s.ok()) return Error{s.error()};
      AGRIMAP_EDIT_TRY(at, r.point("at"));
      op = kind == "lane_add_node" ? LaneOp(LaneAddNode{at}) : LaneOp(LaneDeleteNode{at});
    } else if (kind == "lane_add_edge") {
      LaneAddEdge a;
      if (auto s = only({"from", "to", "edge_kind", "width", "one_way"}); !s.ok()) {
        return Error{s.error()};
      }
      AGRIMAP_EDIT_TRY(a.from, r.point("from"));
      AGRIMAP_EDIT_TRY(a.to, r.point("to"));
      if (r.has("edge_kind")) {
        std::string name;
        AGRIMAP_EDIT_TRY(name, r.text("edge_kind"));
        const auto k = parse_lane_edge_kind(name);
        if (!k) return Error{r.where() + "'edge_kind' must be lane, headland or row_end"};
        a.kind = *k;
      }
      if (r.has("width")) AGRIMAP_EDIT_TRY(a.width, r.number("width", 0.0, true));
      if (r.has("one_way")) AGRIMAP_EDIT_TRY(a.one_way, r.flag("one_way"));
      op = a;
    } else if (kind == "lane_split_edge") {
      LaneSplitEdge e;
      if (auto s = only({"from", "to", "at"}); !s.ok()) return Error{s.error()};
      AGRIMAP_EDIT_TRY(e.from, r.point("from"));
      AGRIMAP_EDIT_TRY(e.to, r.point("to"));
      AGRIMAP_EDIT_TRY(e.at, r.point("at"));
      op = e;
    } else if (kind == "lane_delete_edge" || kind == "lane_block_edge" ||
               kind == "lane_edge_cost") {
      const bool block = kind == "lane_block_edge", cost = kind == "lane_edge_cost";
      const std::set<std::string> extra =
          block ? std::set<std::string>{"blocked"}
                : (cost ? std::set<std::string>{"factor"} : std::set<std::string>{});
      std::set<std::string> keys = {"from", "to"};
      keys.insert(extra.begin(), extra.end());
      if (auto s = only(keys); !s.ok()) return Error{s.error()};
      Eigen::Vector2d from, to;
      AGRIMAP_EDIT_TRY(from, r.point("from"));
      AGRIMAP_EDIT_TRY(to, r.point("to"));
      if (block) {
        LaneBlockEdge b{from, to, true};
        AGRIMAP_EDIT_TRY(b.blocked, r.flag("blocked"));
        op = b;
      } else if (cost) {
        LaneEdgeCost c{from, to, 1.0};
        AGRIMAP_EDIT_TRY(c.factor, r.number("factor", 0.0, false));
        op = c;
      } else {
        op = LaneDeleteEdge{from, to};
      }
    } else {  // lane_route
      LaneRoutePoints p;
      if (auto s = only({"start", "goal"}); !s.ok()) return Error{s.error()};
      AGRIMAP_EDIT_TRY(p.start, r.point("start"));
      AGRIMAP_EDIT_TRY(p.goal, r.point("goal"));
      op = p;
    }
    LaneEdit e{op, kLaneTolerance};
    if (r.has("tolerance")) AGRIMAP_EDIT_TRY(e.tolerance, r.number("tolerance", 0.0, false));
    return EditOp(e);
  }
};

struct Writer {
  json& j;
  void ends(const Eigen::Vector2d& from, const Eigen::Vector2d& to) {
    j["from"] = point_json(from);
    j["to"] = point_json(to);
  }
  void operator()(const LaneMoveNode& m) {
    j["at"] = point_json(m.at);
    j["to"] = point_json(m.to);
  }
  void operator()(const LaneAddNode& a) { j["at"] = point_json(a.at); }
  void operator()(const LaneDeleteNode& d) { j["at"] = point_json(d.at); }
  void operator()(const LaneAddEdge& a) {
    ends(a.from, a.to);
    j["edge_kind"] = to_string(a.kind);
    j["width"] = a.width;
    j["one_way"] = a.one_way;
  }
  void operator()(const LaneDeleteEdge& d) { ends(d.from, d.to); }
  void operator()(const LaneSplitEdge& s) {
    ends(s.from, s.to);
    j["at"] = point_json(s.at);
  }
  void operator()(const LaneBlockEdge& b) {
    ends(b.from, b.to);
    j["blocked"] = b.blocked;
  }
  void operator()(const LaneEdgeCost& c) {
    ends(c.from, c.to);
    j["factor"] = c.factor;
  }
  void operator()(const LaneRoutePoints& p) {
    j["start"] = point_json(p.start);
    j["goal"] = point_json(p.goal);
  }
};

}  // namespace

std::optional<Expected<EditOp>> lane_edit_from(const std::string& kind, const Reader& r) {
  for (std::size_t i = 0; i < std::variant_size_v<LaneOp>; ++i) {
    static const LaneOp kinds[] = {LaneMoveNode{},  LaneAddNode{},    LaneDeleteNode{},
                                   LaneAddEdge{},   LaneDeleteEdge{}, LaneSplitEdge{},
                                   LaneBlockEdge{}, LaneEdgeCost{},   LaneRoutePoints{}};
    if (kind == lane_kind_name(kinds[i])) return LaneReader{r}.read(kind);
  }
  return std::nullopt;
}

void lane_edit_to(const LaneEdit& e, json& j) {
  std::visit(Writer{j}, e.op);
  j["tolerance"] = e.tolerance;
}

}  // namespace agrimap::edit::detail
