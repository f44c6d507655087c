// The one declaration of every parameter of the afpcp_slam plugin, bound to the option structs
// the stages read: each step receives its own member of Config. The afpcp pipeline and its
// control group (cartographer2d) share this table; they differ only in the defaults of the
// three stage switches (height_filter, ring_selection, deskew).
#pragma once

#include <memory>

#include "cloud_stages.h"
#include "deskew.h"
#include "local_slam.h"
#include "pipeline/param_table.h"
#include "pose_graph.h"

namespace agrimap::afpcp {

// Which stages the variant runs by default.
enum class Variant { kAfpcp, kControlGroup };

// One slice per step; the defaults are the option structs' member initialisers (AF-PCP's).
struct Config {
  RoiOptions roi;                // the paper's LiDAR region of interest (Sec. 2.2.1)
  DeskewOptions deskew;          // formulas 5-6b
  ProjectionOptions projection;  // formulas 1-4
  LocalSlamOptions local;        // Cartographer-style local trajectory builder
  GlobalSlamOptions global;      // pose graph and loop closure
  MapOptions map;                // the final occupancy grid
};

// The defaults of `variant`: the control group keeps every height and only the horizontal
// ring, and does not deskew.
Config variant_defaults(Variant variant);

// The table with the defaults of `variant`.
std::shared_ptr<const pipeline::ParamTable<Config>> param_table(Variant variant);

}  // namespace agrimap::afpcp
