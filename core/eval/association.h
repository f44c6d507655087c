// Stamp association of an estimated trajectory with a reference, as evo's
// `associate_trajectories` does it but strictly one-to-one.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "model/expected.h"
#include "model/trajectory.h"

namespace agrimap::eval {

// Matching tolerance and clock offset of the estimate.
struct AssociationOptions {
  double max_diff = 0.01;  // [s] largest accepted |t_ref - (t_est + offset)| (evo's default)
  double offset = 0.0;     // [s] added to every estimate stamp before matching
};

// Index pairs (ref_indices[k], est_indices[k]) of associated poses, in reference order.
struct Association {
  std::vector<std::size_t> ref_indices;
  std::vector<std::size_t> est_indices;
  double max_abs_diff = 0.0;  // [s] largest stamp difference among the accepted pairs
  std::vector<std::string> warnings;
  std::size_t size() const { return ref_indices.size(); }
};

// Two trajectories of equal length whose k-th poses belong together.
struct AssociatedTrajectories {
  Trajectory ref;
  Trajectory est;
  Association association;
};

// Nearest-stamp lookup in one trajectory, sorted once (the trajectory need not be sorted).
class StampIndex {
 public:
  // Stamps are shifted by `offset` [s] before matching.
  explicit StampIndex(const Trajectory& trajectory, double offset = 0.0);
  // Index (into the trajectory) of the pose nearest to `stamp` [s] within `max_diff` [s],
  // the earlier one on a tie; `diff` receives |difference|. nullopt when none is that near.
  std::optional<std::size_t> nearest(double stamp, double max_diff, double* diff = nullptr) const;

 private:
  std::vector<std::size_t> order_;  // trajectory indices by stamp
  std::vector<double> stamps_;      // sorted, offset applied
};

// For each reference pose, the estimate pose with the nearest stamp within max_diff. An
// estimate pose claimed by several reference poses goes to the nearest (the earlier one on a
// tie); the others stay unmatched. Errors: an empty trajectory, no pair within max_diff
// (the message gives both stamp ranges), or max_diff < 0.
Expected<Association> associate(const Trajectory& ref, const Trajectory& est,
                                const AssociationOptions& options = {});

// associate() and the two reduced trajectories (estimate stamps keep their own values).
Expected<AssociatedTrajectories> associate_trajectories(const Trajectory& ref,
                                                        const Trajectory& est,
                                                        const AssociationOptions& options = {});

}  // namespace agrimap::eval
