// Operator corrections of a 2D pose graph (issue 19): manual loop closures and rejected
// automatic ones, and the view of a finished graph the workbench draws them on.
//
// A correction names its two poses by stamp, never by index, so it still finds them after a
// re-run renumbers the graph: the node is the scan (pose-graph node) with that stamp, the
// submap the one whose first scan has that stamp. The guess of a manual closure is relative
// (T_submap_node, where the operator placed the scan over the submap), so it survives the map
// frame moving when the graph is optimised again.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "model/expected.h"
#include "model/trajectory.h"

namespace agrimap {

// Stamps within this of each other name the same pose [s]: a project stores them with
// round-trip precision, this only absorbs a log's own rounding.
constexpr double kPoseStampTolerance = 1e-4;

struct PoseConstraintEdit {
  enum class Kind { kAdd, kRemove };
  Kind kind = Kind::kAdd;
  double node_stamp = 0.0;    // [s] the scan
  double submap_stamp = 0.0;  // [s] the first scan of the submap
  // kAdd only: T_submap_node as the operator placed it [m, rad], and whether the pipeline's
  // scan matcher refines it (false: taken as measured).
  Pose2 guess;
  bool refine = true;
};

// The name under which a pose-graph step reads the corrections in effect (PoseGraphEdits).
constexpr const char* kPoseGraphEditsInput = "pose_graph_edits";

// The corrections in effect, in order: the input of a pose-graph step.
struct PoseGraphEdits {
  std::vector<PoseConstraintEdit> edits;
};
inline std::size_t product_bytes(const PoseGraphEdits& e) {
  return sizeof(e) + e.edits.size() * sizeof(PoseConstraintEdit);
}

// A manual closure refined by the pipeline's matcher.
struct ConstraintMatch {
  Pose2 relative;      // T_submap_node [m, rad]
  double score = 0.0;  // the matcher's score (as the automatic closures' min_score reads it)
};

// The pipeline's own scan matcher, kept with the graph so that the workbench can preview a
// manual closure exactly as the re-run will compute it.
class ConstraintMatcher {
 public:
  virtual ~ConstraintMatcher() = default;
  // Refines `guess` (T_submap_node); errors name a stamp that matches no node or submap.
  virtual Expected<ConstraintMatch> match(double node_stamp, double submap_stamp,
                                          const Pose2& guess) const = 0;
  // The node's scan points in its own frame [m] (empty for an unknown stamp).
  virtual std::vector<Eigen::Vector2d> scan(double node_stamp) const = 0;
};

// A finished pose graph as the workbench draws it; poses in the map frame [m, rad].
struct PoseGraph2D {
  struct Link {
    int node = 0, submap = 0;  // indices into nodes / submaps
    double score = 0.0;
    enum class Origin { kAutomatic, kManual } origin = Origin::kAutomatic;
    bool rejected = false;  // an automatic closure the operator removed (not in the graph)
  };
  struct Node {
    double stamp = 0.0;
    Pose2 pose;
    std::vector<int> submaps;  // the submaps it went into
  };
  struct Submap {
    double stamp = 0.0;  // of its first scan
    Pose2 pose;          // T_map_submap
  };
  std::string frame_id = "map";
  std::vector<Node> nodes;
  std::vector<Submap> submaps;
  std::vector<Link> links;                           // loop closures, automatic and manual
  std::vector<std::string> edit_problems;            // corrections that found no pose, by edit
  std::shared_ptr<const ConstraintMatcher> matcher;  // null: no previews

  // Index of the node / submap with `stamp`, -1 when none is within kPoseStampTolerance.
  int find_node(double stamp) const;
  int find_submap(double stamp) const;
};
std::size_t product_bytes(const PoseGraph2D& g);

}  // namespace agrimap
