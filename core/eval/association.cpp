#include "eval/association.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <sstream>

namespace agrimap::eval {
namespace {

std::string stamp_range(const Trajectory& t, double offset) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const Pose3& p : t.poses) {
    lo = std::min(lo, p.stamp + offset);
    hi = std::max(hi, p.stamp + offset);
  }
  std::ostringstream s;
  s.precision(15);
  s << '[' << lo << ", " << hi << "] s";
  return s.str();
}

}  // namespace

StampIndex::StampIndex(const Trajectory& trajectory, double offset)
    : order_(trajectory.size()), stamps_(trajectory.size()) {
  std::iota(order_.begin(), order_.end(), 0);
  std::stable_sort(order_.begin(), order_.end(), [&](std::size_t a, std::size_t b) {
    return trajectory.poses[a].stamp < trajectory.poses[b].stamp;
  });
  for (std::size_t k = 0; k < order_.size(); ++k) {
    stamps_[k] = trajectory.poses[order_[k]].stamp + offset;
  }
}

std::optional<std::size_t> StampIndex::nearest(double stamp, double max_diff, double* diff) const {
  const auto it = std::lower_bound(stamps_.begin(), stamps_.end(), stamp);
  const std::size_t hi = static_cast<std::size_t>(it - stamps_.begin());
  std::optional<std::size_t> best;
  double best_diff = std::numeric_limits<double>::infinity();
  for (std::size_t k = hi > 0 ? hi - 1 : 0; k <= hi && k < stamps_.size(); ++k) {
    const double d = std::abs(stamps_[k] - stamp);
    if (d < best_diff) {
      best_diff = d;
      best = k;
    }
  }
  if (!best || !(best_diff <= max_diff)) return std::nullopt;
  if (diff) *diff = best_diff;
  return order_[*best];
}

Expected<Association> associate(const Trajectory& ref, const Trajectory& est,
                                const AssociationOptions& options) {
  if (ref.empty()) return Error{"reference trajectory is empty"};
  if (est.empty()) return Error{"estimated trajectory is empty"};
  if (!(options.max_diff >= 0.0)) return Error{"association max_diff must be >= 0 s"};

  const StampIndex index(est, options.offset);

  // Nearest estimate per reference pose; then one reference per estimate (the nearest).
  constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();
  std::vector<std::size_t> match(ref.size(), kNone);
  std::vector<double> diff(ref.size(), 0.0);
  std::vector<std::size_t> owner(est.size(), kNone);
  std::size_t conflicts = 0;
  for (std::size_t i = 0; i < ref.size(); ++i) {
    double best_diff = 0.0;
    const auto nearest = index.nearest(ref.poses[i].stamp, options.max_diff, &best_diff);
    if (!nearest) continue;
    const std::size_t j = *nearest;
    if (owner[j] != kNone) {
      ++conflicts;
      if (diff[owner[j]] <= best_diff) continue;  // the earlier claim is at least as near
      match[owner[j]] = kNone;
    }
    owner[j] = i;
    match[i] = j;
    diff[i] = best_diff;
  }

  Association a;
  for (std::size_t i = 0; i < ref.size(); ++i) {
    if (match[i] == kNone) continue;
    a.ref_indices.push_back(i);
    a.est_indices.push_back(match[i]);
    a.max_abs_diff = std::max(a.max_abs_diff, diff[i]);
  }
  if (a.size() == 0) {
    std::ostringstream s;
    s << "no matching stamps between the reference " << stamp_range(ref, 0.0)
      << " and the estimate " << stamp_range(est, options.offset) << " with max difference "
      << options.max_diff << " s (estimate offset " << options.offset << " s)";
    return Error{s.str()};
  }
  if (a.size() == 1) a.warnings.push_back("only 1 pose associated");
  if (a.size() < ref.size()) {
    a.warnings.push_back("associated " + std::to_string(a.size()) + " of " +
                         std::to_string(ref.size()) + " reference poses");
  }
  if (conflicts > 0) {
    a.warnings.push_back(std::to_string(conflicts) +
                         " reference poses competed for an estimate pose; kept the nearest");
  }
  return a;
}

Expected<AssociatedTrajectories> associate_trajectories(const Trajectory& ref,
                                                        const Trajectory& est,
                                                        const AssociationOptions& options) {
  auto a = associate(ref, est, options);
  if (!a) return Error{a.error()};
  AssociatedTrajectories out;
  out.ref.frame_id = ref.frame_id;
  out.ref.child_frame_id = ref.child_frame_id;
  out.est.frame_id = est.frame_id;
  out.est.child_frame_id = est.child_frame_id;
  out.ref.poses.reserve(a->size());
  out.est.poses.reserve(a->size());
  for (std::size_t k = 0; k < a->size(); ++k) {
    out.ref.poses.push_back(ref.poses[a->ref_indices[k]]);
    out.est.poses.push_back(est.poses[a->est_indices[k]]);
  }
  out.association = std::move(*a);
  return out;
}

}  // namespace agrimap::eval
