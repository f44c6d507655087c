#include "model/transform_tree.h"

#include <algorithm>
#include <set>

namespace agrimap {

Eigen::Isometry3d interpolate(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b,
                              double fraction) {
  const Eigen::Quaterniond qa(a.rotation()), qb(b.rotation());
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() = qa.slerp(fraction, qb).normalized().toRotationMatrix();
  out.translation() = (1.0 - fraction) * a.translation() + fraction * b.translation();
  return out;
}

Status TransformTree::add(const StampedTransform& t, bool is_static) {
  if (t.parent.empty() || t.child.empty() || t.parent == t.child) {
    return Error{"transform '" + t.parent + "' -> '" + t.child + "' has an invalid frame name"};
  }
  auto [it, inserted] = edges_.try_emplace(t.child);
  Edge& edge = it->second;
  if (inserted) {
    edge.parent = t.parent;
    edge.is_static = is_static;
  } else if (edge.parent != t.parent) {
    return Error{"frame '" + t.child + "' has two parents: '" + edge.parent + "' and '" + t.parent +
                 "'"};
  }
  if (is_static) {  // the latest static transform replaces the previous one
    edge.is_static = true;
    edge.samples.assign(1, t);
    return Status::Ok();
  }
  auto pos =
      std::upper_bound(edge.samples.begin(), edge.samples.end(), t.stamp,
                       [](double s, const StampedTransform& sample) { return s < sample.stamp; });
  edge.samples.insert(pos, t);
  return Status::Ok();
}

Expected<Eigen::Isometry3d> TransformTree::edge_at(const std::string& child, const Edge& edge,
                                                   double stamp, double tolerance) const {
  const auto& s = edge.samples;
  if (edge.is_static || s.size() == 1) {
    if (edge.is_static || std::abs(stamp - s.front().stamp) <= tolerance) {
      return s.front().T_parent_child;
    }
  }
  const auto name = "'" + edge.parent + "' -> '" + child + "'";
  if (stamp < s.front().stamp || stamp > s.back().stamp) {
    const auto& nearest = stamp < s.front().stamp ? s.front() : s.back();
    if (std::abs(stamp - nearest.stamp) <= tolerance) return nearest.T_parent_child;
    return Error{"transform " + name + " is not known at t = " + std::to_string(stamp) +
                 " s (samples span " + std::to_string(s.front().stamp) + " .. " +
                 std::to_string(s.back().stamp) + " s)"};
  }
  auto hi = std::lower_bound(s.begin(), s.end(), stamp,
                             [](const StampedTransform& a, double t) { return a.stamp < t; });
  if (hi == s.begin()) return hi->T_parent_child;
  auto lo = hi - 1;
  const double span = hi->stamp - lo->stamp;
  const double f = span > 0.0 ? (stamp - lo->stamp) / span : 0.0;
  return interpolate(lo->T_parent_child, hi->T_parent_child, f);
}

std::vector<std::string> TransformTree::chain_to_root(const std::string& frame) const {
  std::vector<std::string> chain{frame};
  std::set<std::string> seen{frame};
  for (auto it = edges_.find(frame); it != edges_.end(); it = edges_.find(it->second.parent)) {
    if (!seen.insert(it->second.parent).second) break;  // a cycle: stop, lookup will fail
    chain.push_back(it->second.parent);
  }
  return chain;
}

Expected<Eigen::Isometry3d> TransformTree::lookup(const std::string& target,
                                                  const std::string& source, double stamp,
                                                  double tolerance) const {
  if (target == source) return Eigen::Isometry3d::Identity();
  for (const auto* f : {&target, &source}) {
    if (!has_frame(*f)) return Error{"frame '" + *f + "' is not in the transform tree"};
  }
  const auto up_source = chain_to_root(source);
  const auto up_target = chain_to_root(target);
  const auto common =
      std::find_first_of(up_source.begin(), up_source.end(), up_target.begin(), up_target.end());
  if (common == up_source.end()) {
    return Error{"frames '" + target + "' and '" + source + "' are not connected"};
  }
  // T_ancestor_frame for a frame below the common ancestor.
  auto to_ancestor = [&](const std::vector<std::string>& chain) -> Expected<Eigen::Isometry3d> {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    for (const auto& frame : chain) {
      if (frame == *common) break;
      auto edge = edge_at(frame, edges_.at(frame), stamp, tolerance);
      if (!edge.ok()) return edge;
      T = *edge * T;
    }
    return T;
  };
  auto T_a_source = to_ancestor(up_source);
  if (!T_a_source.ok()) return T_a_source;
  auto T_a_target = to_ancestor(up_target);
  if (!T_a_target.ok()) return T_a_target;
  return Eigen::Isometry3d(T_a_target->inverse() * *T_a_source);
}

bool TransformTree::has_frame(const std::string& frame) const {
  if (edges_.count(frame)) return true;
  for (const auto& [child, edge] : edges_) {
    if (edge.parent == frame) return true;
  }
  return false;
}

std::vector<std::string> TransformTree::frames() const {
  std::set<std::string> all;
  for (const auto& [child, edge] : edges_) {
    all.insert(child);
    all.insert(edge.parent);
  }
  return {all.begin(), all.end()};
}

std::size_t TransformTree::sample_count() const {
  std::size_t n = 0;
  for (const auto& [child, edge] : edges_) n += edge.samples.size();
  return n;
}

std::size_t product_bytes(const TransformTree& tree) {
  return sizeof(TransformTree) + tree.sample_count() * sizeof(StampedTransform);
}

}  // namespace agrimap
