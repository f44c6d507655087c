#include "model/lane_graph.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>
#include <unordered_set>

namespace agrimap {

const char* to_string(LaneEdgeKind kind) {
  switch (kind) {
    case LaneEdgeKind::kHeadland:
      return "headland";
    case LaneEdgeKind::kRowEnd:
      return "row_end";
    default:
      return "lane";
  }
}

std::optional<LaneEdgeKind> parse_lane_edge_kind(const std::string& text) {
  for (auto k : {LaneEdgeKind::kLane, LaneEdgeKind::kHeadland, LaneEdgeKind::kRowEnd}) {
    if (text == to_string(k)) return k;
  }
  return std::nullopt;
}

std::optional<LaneGraph::Vertex> LaneGraph::vertex(std::uint64_t id) const {
  for (auto [v, end] = boost::vertices(graph_); v != end; ++v) {
    if (graph_[*v].id == id) return *v;
  }
  return std::nullopt;
}

bool LaneGraph::id_taken(std::uint64_t id) const {
  if (vertex(id)) return true;
  for (auto [e, end] = boost::edges(graph_); e != end; ++e) {
    if (graph_[*e].id == id) return true;
  }
  return false;
}

Expected<std::uint64_t> LaneGraph::add_node(const Eigen::Vector2d& position,
                                            std::optional<std::uint64_t> wanted) {
  if (!position.allFinite()) return Error{"lane graph node position is not finite"};
  const std::uint64_t id = wanted.value_or(next_id_);
  if (id_taken(id)) return Error{"lane graph id " + std::to_string(id) + " is already taken"};
  boost::add_vertex(LaneNode{id, position}, graph_);
  next_id_ = std::max(next_id_, id + 1);
  return id;
}

Expected<std::uint64_t> LaneGraph::add_edge(std::uint64_t start_id, std::uint64_t end_id,
                                            LaneEdgeKind kind, double width,
                                            std::optional<std::uint64_t> wanted) {
  const auto a = vertex(start_id), b = vertex(end_id);
  if (!a) return Error{"lane graph edge starts at unknown node " + std::to_string(start_id)};
  if (!b) return Error{"lane graph edge ends at unknown node " + std::to_string(end_id)};
  if (!std::isfinite(width) || width < 0.0) {
    return Error{"lane graph edge width must be finite and at least 0 m"};
  }
  const std::uint64_t id = wanted.value_or(next_id_);
  if (id_taken(id)) return Error{"lane graph id " + std::to_string(id) + " is already taken"};
  boost::add_edge(*a, *b, LaneEdge{id, width, kind}, graph_);
  next_id_ = std::max(next_id_, id + 1);
  return id;
}

std::vector<LaneNode> LaneGraph::nodes() const {
  std::vector<LaneNode> out;
  for (auto [v, end] = boost::vertices(graph_); v != end; ++v) out.push_back(graph_[*v]);
  return out;
}

std::vector<LaneGraph::EdgeView> LaneGraph::edges() const {
  std::vector<EdgeView> out;
  for (auto [e, end] = boost::edges(graph_); e != end; ++e) {
    out.push_back(
        {graph_[*e], graph_[boost::source(*e, graph_)].id, graph_[boost::target(*e, graph_)].id});
  }
  std::sort(out.begin(), out.end(),
            [](const EdgeView& a, const EdgeView& b) { return a.edge.id < b.edge.id; });
  return out;
}

Expected<LaneGraph> LaneGraph::from_parts(const std::string& frame,
                                          const std::vector<LaneNode>& nodes,
                                          const std::vector<EdgeView>& edges) {
  LaneGraph g;
  g.frame_id = frame;
  std::unordered_set<std::uint64_t> taken;
  std::unordered_map<std::uint64_t, Vertex> at;
  auto take = [&](std::uint64_t id) -> Status {
    if (id == 0 || !taken.insert(id).second) {
      return Error{"lane graph id " + std::to_string(id) + " is taken or 0"};
    }
    g.next_id_ = std::max(g.next_id_, id + 1);
    return {};
  };
  for (const auto& n : nodes) {
    if (!n.position.allFinite()) return Error{"lane graph node position is not finite"};
    if (auto s = take(n.id); !s.ok()) return Error{s.error()};
    at[n.id] = boost::add_vertex(n, g.graph_);
  }
  for (const auto& e : edges) {
    const auto a = at.find(e.start_id), b = at.find(e.end_id);
    if (a == at.end() || b == at.end()) {
      return Error{"lane graph edge " + std::to_string(e.edge.id) + " joins an unknown node"};
    }
    if (!std::isfinite(e.edge.width) || e.edge.width < 0.0 || !(e.edge.cost_factor > 0.0) ||
        !std::isfinite(e.edge.cost_factor)) {
      return Error{"lane graph edge " + std::to_string(e.edge.id) +
                   ": width must be >= 0 m and the cost factor finite and > 0"};
    }
    if (auto s = take(e.edge.id); !s.ok()) return Error{s.error()};
    boost::add_edge(a->second, b->second, e.edge, g.graph_);
  }
  return g;
}

bool LaneGraph::set_edge_state(std::uint64_t edge_id, bool blocked, double cost_factor) {
  if (!(cost_factor > 0.0) || !std::isfinite(cost_factor)) return false;
  for (auto [e, end] = boost::edges(graph_); e != end; ++e) {
    if (graph_[*e].id != edge_id) continue;
    graph_[*e].blocked = blocked;
    graph_[*e].cost_factor = cost_factor;
    return true;
  }
  return false;
}

std::optional<LaneNode> LaneGraph::node(std::uint64_t id) const {
  const auto v = vertex(id);
  if (!v) return std::nullopt;
  return graph_[*v];
}

double LaneGraph::length(const EdgeView& edge) const {
  const auto a = node(edge.start_id), b = node(edge.end_id);
  return a && b ? (b->position - a->position).norm() : 0.0;
}

bool LaneGraph::operator==(const LaneGraph& o) const {
  if (frame_id != o.frame_id || node_count() != o.node_count()) return false;
  const auto na = nodes(), nb = o.nodes();
  for (std::size_t i = 0; i < na.size(); ++i) {
    if (na[i].id != nb[i].id || na[i].position != nb[i].position) return false;
  }
  const auto ea = edges(), eb = o.edges();
  if (ea.size() != eb.size()) return false;
  for (std::size_t i = 0; i < ea.size(); ++i) {
    if (ea[i].edge.id != eb[i].edge.id || ea[i].edge.width != eb[i].edge.width ||
        ea[i].edge.kind != eb[i].edge.kind || ea[i].edge.blocked != eb[i].edge.blocked ||
        ea[i].edge.cost_factor != eb[i].edge.cost_factor || ea[i].start_id != eb[i].start_id ||
        ea[i].end_id != eb[i].end_id) {
      return false;
    }
  }
  return true;
}

std::size_t product_bytes(const LaneGraph& graph) {
  return sizeof(graph) + graph.node_count() * (sizeof(LaneNode) + 32) +
         graph.edge_count() * (sizeof(LaneEdge) + 48);
}

}  // namespace agrimap
