#include "edit/lane_edit.h"

#include <algorithm>
#include <limits>
#include <optional>

namespace agrimap::edit {

namespace {

std::string xy(const Eigen::Vector2d& p) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "(%.2f, %.2f)", p.x(), p.y());
  return buf;
}

// The nearest node within `tol` of `p`.
Expected<std::uint64_t> find_node(const LaneParts& g, const Eigen::Vector2d& p, double tol) {
  std::optional<std::uint64_t> best;
  double d = tol * tol;
  for (const auto& n : g.nodes) {
    const double e = (n.position - p).squaredNorm();
    if (e <= d) d = e, best = n.id;
  }
  if (!best) return Error{"no lane-graph node within " + std::to_string(tol) + " m of " + xy(p)};
  return *best;
}

// Indices of the edges joining a and b (either direction).
Expected<std::vector<std::size_t>> find_edges(const LaneParts& g, const Eigen::Vector2d& from,
                                              const Eigen::Vector2d& to, double tol) {
  auto a = find_node(g, from, tol);
  if (!a.ok()) return Error{a.error()};
  auto b = find_node(g, to, tol);
  if (!b.ok()) return Error{b.error()};
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < g.edges.size(); ++i) {
    const auto& e = g.edges[i];
    if ((e.start_id == *a && e.end_id == *b) || (e.start_id == *b && e.end_id == *a)) {
      out.push_back(i);
    }
  }
  if (out.empty()) return Error{"no lane-graph edge between " + xy(from) + " and " + xy(to)};
  return out;
}

LaneNode* node_of(LaneParts& g, std::uint64_t id) {
  for (auto& n : g.nodes) {
    if (n.id == id) return &n;
  }
  return nullptr;
}

struct Applier {
  LaneParts& g;
  double tol;

  Expected<std::size_t> operator()(const LaneMoveNode& m) {
    auto id = find_node(g, m.at, tol);
    if (!id.ok()) return Error{id.error()};
    node_of(g, *id)->position = m.to;
    return std::size_t{1};
  }
  Expected<std::size_t> operator()(const LaneAddNode& a) {
    if (find_node(g, a.at, tol).ok()) {
      return Error{"a lane-graph node is already within " + std::to_string(tol) + " m of " +
                   xy(a.at)};
    }
    g.nodes.push_back({g.next_id++, a.at});
    return std::size_t{1};
  }
  Expected<std::size_t> operator()(const LaneDeleteNode& d) {
    auto id = find_node(g, d.at, tol);
    if (!id.ok()) return Error{id.error()};
    const std::size_t before = g.edges.size();
    g.edges.erase(
        std::remove_if(g.edges.begin(), g.edges.end(),
                       [&](const auto& e) { return e.start_id == *id || e.end_id == *id; }),
        g.edges.end());
    g.nodes.erase(std::remove_if(g.nodes.begin(), g.nodes.end(),
                                 [&](const LaneNode& n) { return n.id == *id; }),
                  g.nodes.end());
    return 1 + before - g.edges.size();
  }
  Expected<std::size_t> operator()(const LaneAddEdge& a) {
    auto s = find_node(g, a.from, tol);
    if (!s.ok()) return Error{s.error()};
    auto t = find_node(g, a.to, tol);
    if (!t.ok()) return Error{t.error()};
    if (*s == *t) return Error{"both ends of the new edge are the node at " + xy(a.from)};
    if (find_edges(g, a.from, a.to, tol).ok()) {
      return Error{"there is already an edge between " + xy(a.from) + " and " + xy(a.to)};
    }
    LaneEdge e;
    e.kind = a.kind;
    e.width = a.width;
    e.id = g.next_id++;
    g.edges.push_back({e, *s, *t});
    if (a.one_way) return std::size_t{1};
    e.id = g.next_id++;
    g.edges.push_back({e, *t, *s});
    return std::size_t{2};
  }
  Expected<std::size_t> operator()(const LaneDeleteEdge& d) {
    auto found = find_edges(g, d.from, d.to, tol);
    if (!found.ok()) return Error{found.error()};
    for (auto it = found->rbegin(); it != found->rend(); ++it) g.edges.erase(g.edges.begin() + *it);
    return found->size();
  }
  Expected<std::size_t> operator()(const LaneSplitEdge& s) {
    auto found = find_edges(g, s.from, s.to, tol);
    if (!found.ok()) return Error{found.error()};
    const std::uint64_t mid = g.next_id++;
    g.nodes.push_back({mid, s.at});
    for (std::size_t i : *found) {
      LaneGraph::EdgeView second = g.edges[i];
      second.edge.id = g.next_id++;
      second.start_id = mid;
      g.edges[i].end_id = mid;
      g.edges.push_back(second);
    }
    return 1 + 2 * found->size();
  }
  Expected<std::size_t> operator()(const LaneBlockEdge& b) {
    auto found = find_edges(g, b.from, b.to, tol);
    if (!found.ok()) return Error{found.error()};
    for (std::size_t i : *found) g.edges[i].edge.blocked = b.blocked;
    return found->size();
  }
  Expected<std::size_t> operator()(const LaneEdgeCost& c) {
    if (!(c.factor > 0.0)) return Error{"a cost factor must be > 0"};
    auto found = find_edges(g, c.from, c.to, tol);
    if (!found.ok()) return Error{found.error()};
    for (std::size_t i : *found) g.edges[i].edge.cost_factor = c.factor;
    return found->size();
  }
  Expected<std::size_t> operator()(const LaneRoutePoints&) { return std::size_t{0}; }
};

}  // namespace

const char* lane_kind_name(const LaneOp& op) {
  static const char* const kNames[] = {"lane_move_node",  "lane_add_node",    "lane_delete_node",
                                       "lane_add_edge",   "lane_delete_edge", "lane_split_edge",
                                       "lane_block_edge", "lane_edge_cost",   "lane_route"};
  static_assert(std::size(kNames) == std::variant_size_v<LaneOp>);
  return kNames[op.index()];
}

LaneParts to_parts(const LaneGraph& graph) {
  LaneParts p;
  p.frame = graph.frame_id;
  p.nodes = graph.nodes();
  p.edges = graph.edges();
  for (const auto& n : p.nodes) p.next_id = std::max(p.next_id, n.id + 1);
  for (const auto& e : p.edges) p.next_id = std::max(p.next_id, e.edge.id + 1);
  return p;
}

Expected<LaneGraph> to_graph(const LaneParts& parts) {
  return LaneGraph::from_parts(parts.frame, parts.nodes, parts.edges);
}

Expected<std::size_t> apply_lane_edit(const LaneEdit& edit, LaneParts& parts) {
  if (!(edit.tolerance > 0.0)) return Error{"the node tolerance must be > 0 m"};
  return std::visit(Applier{parts, edit.tolerance}, edit.op);
}

}  // namespace agrimap::edit
