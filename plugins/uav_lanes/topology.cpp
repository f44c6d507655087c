#include "topology.h"

#include <boost/graph/connected_components.hpp>

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <set>

#include "lane_graph_builder.h"
namespace agrimap::uav {
namespace {

const int kDx[8] = {1, 1, 0, -1, -1, -1, 0, 1}, kDy[8] = {0, 1, 1, 1, 0, -1, -1, -1};

// Zhang-Suen thinning of a 0/1 image with a zero border.
void thin(cv::Mat& im) {
  std::vector<cv::Point> del;
  for (bool changed = true; changed;) {
    changed = false;
    for (int pass = 0; pass < 2; ++pass) {
      del.clear();
      for (int y = 1; y + 1 < im.rows; ++y) {
        for (int x = 1; x + 1 < im.cols; ++x) {
          if (!im.at<std::uint8_t>(y, x)) continue;
          // p2..p9 clockwise from north (y - 1 is north in image terms; symmetric anyway).
          const int p[8] = {im.at<std::uint8_t>(y - 1, x), im.at<std::uint8_t>(y - 1, x + 1),
                            im.at<std::uint8_t>(y, x + 1), im.at<std::uint8_t>(y + 1, x + 1),
                            im.at<std::uint8_t>(y + 1, x), im.at<std::uint8_t>(y + 1, x - 1),
                            im.at<std::uint8_t>(y, x - 1), im.at<std::uint8_t>(y - 1, x - 1)};
          int b = 0, a = 0;
          for (int k = 0; k < 8; ++k) b += p[k], a += (!p[k] && p[(k + 1) % 8]);
          if (b < 2 || b > 6 || a != 1) continue;
          if (pass == 0 && ((p[0] && p[2] && p[4]) || (p[2] && p[4] && p[6]))) continue;
          if (pass == 1 && ((p[0] && p[2] && p[6]) || (p[0] && p[4] && p[6]))) continue;
          del.emplace_back(x, y);
        }
      }
      for (const auto& q : del) im.at<std::uint8_t>(q) = 0;
      changed |= !del.empty();
    }
  }
}

struct RawEdge {
  int a = -1, b = -1;  // node ids
  std::vector<cv::Point> pixels;
  double length = 0, width = 1e300;
  bool alive = true;
};

}  // namespace

std::vector<std::uint8_t> free_space_skeleton(const OccupancyGrid& map,
                                              std::vector<float>* dist_m) {
  const int w = map.width(), h = map.height();
  cv::Mat free = cv::Mat::zeros(h + 2, w + 2, CV_8U);
  for (int cy = 0; cy < h; ++cy) {
    for (int cx = 0; cx < w; ++cx) free.at<std::uint8_t>(cy + 1, cx + 1) = map.at(cx, cy) == 0;
  }
  if (dist_m) {
    cv::Mat d;
    cv::distanceTransform(free, d, cv::DIST_L2, cv::DIST_MASK_PRECISE);
    dist_m->assign(map.data.size(), 0.0f);
    for (int cy = 0; cy < h; ++cy) {
      for (int cx = 0; cx < w; ++cx) {
        (*dist_m)[map.geometry.index(cx, cy)] = d.at<float>(cy + 1, cx + 1) * map.resolution();
      }
    }
  }
  thin(free);
  std::vector<std::uint8_t> out(map.data.size(), 0);
  for (int cy = 0; cy < h; ++cy) {
    for (int cx = 0; cx < w; ++cx)
      out[map.geometry.index(cx, cy)] = free.at<std::uint8_t>(cy + 1, cx + 1);
  }
  return out;
}

namespace {
TopoGraph largest_component(const TopoGraph& g, std::size_t* dropped);
}  // namespace

Expected<TopologyResult> compute_topology(const OccupancyGrid& map, const TopologyOptions& o) {
  if (!map.valid() || map.width() < 3 || map.height() < 3)
    return Error{"topology: the structure map is empty or invalid"};
  std::vector<float> dist;
  const std::vector<std::uint8_t> skel = free_space_skeleton(map, &dist);
  const int w = map.width(), h = map.height();
  auto on = [&](int x, int y) {
    return x >= 0 && y >= 0 && x < w && y < h && skel[map.geometry.index(x, y)];
  };
  // Runs of skeleton pixels around a pixel: 1 at a line end, 2 along a line, 3+ at a junction.
  auto runs = [&](int x, int y) {
    int n = 0;
    for (int k = 0; k < 8; ++k)
      n += on(x + kDx[k], y + kDy[k]) && !on(x + kDx[(k + 1) % 8], y + kDy[(k + 1) % 8]);
    return n;
  };
  // Nodes: skeleton pixels with other than two runs; touching junction pixels merge.
  cv::Mat node_id(h, w, CV_32S, cv::Scalar(-1));
  std::vector<Eigen::Vector2d> node_sum;
  std::vector<int> node_count;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      if (!on(x, y) || runs(x, y) == 2 || node_id.at<int>(y, x) >= 0) continue;
      const int id = static_cast<int>(node_sum.size());
      node_sum.emplace_back(0, 0);
      node_count.push_back(0);
      std::vector<cv::Point> stack = {{x, y}};
      node_id.at<int>(y, x) = id;
      while (!stack.empty()) {
        const cv::Point p = stack.back();
        stack.pop_back();
        node_sum[id] += map.geometry.cell_centre(p.x, p.y);
        ++node_count[id];
        for (int k = 0; k < 8; ++k) {
          const int a = p.x + kDx[k], b = p.y + kDy[k];
          if (on(a, b) && runs(a, b) > 2 && runs(p.x, p.y) > 2 && node_id.at<int>(b, a) < 0) {
            node_id.at<int>(b, a) = id;
            stack.emplace_back(a, b);
          }
        }
      }
    }
  }
  if (node_sum.empty()) return Error{"topology: the structure map has no free space to route in"};
  // Edges: walk from every node pixel along degree-2 pixels to the next node.
  std::vector<RawEdge> edges;
  cv::Mat used = cv::Mat::zeros(h, w, CV_8U);
  std::set<std::pair<std::pair<int, int>, std::pair<int, int>>> direct;  // node-pixel steps
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const int a = node_id.at<int>(y, x);
      if (a < 0) continue;
      for (int k = 0; k < 8; ++k) {
        int px = x + kDx[k], py = y + kDy[k];
        if (!on(px, py) || used.at<std::uint8_t>(py, px)) continue;
        const int nb = node_id.at<int>(py, px);
        if (nb >= 0) {
          const std::pair<int, int> u(x, y), v(px, py);
          if (nb == a || !direct.insert({std::min(u, v), std::max(u, v)}).second) continue;
          RawEdge d;
          d.a = a, d.b = nb, d.pixels = {cv::Point(x, y), cv::Point(px, py)};
          edges.push_back(std::move(d));
          continue;
        }
        RawEdge e;
        e.a = a, e.b = -1, e.pixels = {cv::Point(x, y)};
        int cx = x, cy = y;
        while (true) {
          e.pixels.emplace_back(px, py);
          used.at<std::uint8_t>(py, px) = 1;
          int nx = -1, ny = -1;
          // Side neighbours before diagonal ones: at a junction the diagonal pixels belong to
          // the other branches.
          for (int jj = 0; jj < 8 && e.b < 0; ++jj) {
            const int j = jj < 4 ? 2 * jj : 2 * (jj - 4) + 1;
            const int qx = px + kDx[j], qy = py + kDy[j];
            if (!on(qx, qy) || (qx == cx && qy == cy)) continue;
            if (node_id.at<int>(qy, qx) >= 0 && !(qx == x && qy == y && e.pixels.size() < 3)) {
              e.b = node_id.at<int>(qy, qx);
              e.pixels.emplace_back(qx, qy);
            } else if (nx < 0 && !used.at<std::uint8_t>(qy, qx) && node_id.at<int>(qy, qx) < 0) {
              nx = qx, ny = qy;
            }
          }
          if (e.b >= 0 || nx < 0) break;
          cx = px, cy = py, px = nx, py = ny;
        }
        if (e.b >= 0 && !(e.b == a && e.pixels.size() < 5)) {
          edges.push_back(std::move(e));
        } else {  // a dead walk leaves its pixels to the walks of other nodes
          for (std::size_t i = 1; i < e.pixels.size(); ++i) {
            if (node_id.at<int>(e.pixels[i]) < 0) used.at<std::uint8_t>(e.pixels[i]) = 0;
          }
        }
      }
    }
  }
  const double res = map.resolution();
  for (RawEdge& e : edges) {
    for (std::size_t i = 0; i < e.pixels.size(); ++i) {
      const auto& p = e.pixels[i];
      e.width = std::min(e.width, 2.0 * dist[map.geometry.index(p.x, p.y)]);
      if (i) e.length += res * std::hypot(p.x - e.pixels[i - 1].x, p.y - e.pixels[i - 1].y);
    }
  }
  // Pruning, repeated until stable: narrow edges, then end segments (a degree-1 end).
  TopologyResult out;
  const std::size_t n_nodes = node_sum.size();
  for (bool changed = true; changed;) {
    changed = false;
    std::vector<int> deg(n_nodes, 0);
    for (const RawEdge& e : edges) {
      if (e.alive) ++deg[e.a], ++deg[e.b];
    }
    for (RawEdge& e : edges) {
      if (!e.alive) continue;
      if (e.width < o.min_width) {
        e.alive = false, ++out.pruned_narrow, changed = true;
      } else if ((deg[e.a] == 1 || deg[e.b] == 1) && e.length < o.min_end_length &&
                 deg[e.a] + deg[e.b] > 2) {
        e.alive = false, ++out.pruned_ends, changed = true;
        --deg[e.a], --deg[e.b];
      }
    }
  }
  // Boost graph of the surviving edges; nodes without edges are dropped.
  std::vector<int> vertex(n_nodes, -1);
  auto vertex_of = [&](int id) {
    if (vertex[id] < 0) {
      vertex[id] =
          static_cast<int>(boost::add_vertex(TopoNode{node_sum[id] / node_count[id]}, out.graph));
    }
    return static_cast<TopoGraph::vertex_descriptor>(vertex[id]);
  };
  for (const RawEdge& e : edges) {
    if (!e.alive) continue;
    TopoEdge te;
    te.length = e.length;
    te.width = e.width;
    for (const auto& p : e.pixels) te.polyline.push_back(map.geometry.cell_centre(p.x, p.y));
    boost::add_edge(vertex_of(e.a), vertex_of(e.b), te, out.graph);
  }
  if (boost::num_edges(out.graph) > 0) out.graph = largest_component(out.graph, &out.islands);
  return out;
}

namespace {

// The connected part of `g` with the largest total edge length: what pruning leaves of
// clutter (islands of free space between leaves) is not routable to the lanes anyway.
TopoGraph largest_component(const TopoGraph& g, std::size_t* dropped) {
  std::vector<int> comp(boost::num_vertices(g));
  const int n = boost::connected_components(g, comp.data());
  std::vector<double> length(static_cast<std::size_t>(n), 0.0);
  for (auto e : boost::make_iterator_range(boost::edges(g))) {
    length[comp[boost::source(e, g)]] += g[e].length;
  }
  const int best =
      static_cast<int>(std::max_element(length.begin(), length.end()) - length.begin());
  TopoGraph out;
  std::vector<int> id(comp.size(), -1);
  for (std::size_t v = 0; v < comp.size(); ++v) {
    if (comp[v] == best) id[v] = static_cast<int>(boost::add_vertex(g[v], out));
  }
  *dropped = 0;
  for (auto e : boost::make_iterator_range(boost::edges(g))) {
    const auto a = boost::source(e, g), b = boost::target(e, g);
    if (id[a] < 0) {
      ++*dropped;
      continue;
    }
    boost::add_edge(id[a], id[b], g[e], out);
  }
  return out;
}

}  // namespace

Expected<LaneGraph> to_lane_graph(const TopoGraph& g, const std::string& frame, double spacing) {
  LaneGraphBuilder lg;
  std::vector<std::uint64_t> ids(boost::num_vertices(g));
  for (auto v : boost::make_iterator_range(boost::vertices(g))) ids[v] = lg.node(g[v].position);
  for (auto e : boost::make_iterator_range(boost::edges(g))) {
    const TopoEdge& te = g[e];
    std::uint64_t prev = ids[boost::source(e, g)];
    Eigen::Vector2d last = te.polyline.front();
    for (std::size_t i = 1; i + 1 < te.polyline.size(); ++i) {
      if ((te.polyline[i] - last).norm() < spacing) continue;
      last = te.polyline[i];
      const std::uint64_t id = lg.node(last);
      lg.edge(prev, id, te.width);
      lg.edge(id, prev, te.width);
      prev = id;
    }
    const std::uint64_t end = ids[boost::target(e, g)];
    if (end == prev) continue;
    lg.edge(prev, end, te.width);
    lg.edge(end, prev, te.width);
  }
  return lg.build(frame);
}

}  // namespace agrimap::uav
