// The options of the phase-correlation SLAM (Lepej & Rakun 2016, "Simultaneous localisation
// and mapping in a complex field environment"), one struct per stage; the plugin's Config is
// their aggregate and its parameter table binds their members. Defaults are the paper's where
// it states them (Sec. 2.1, 3.2, 3.3) and say why where it does not.
#pragma once

#include <cmath>

#include "ceres_matcher.h"  // afpcp::CeresMatchOptions, CorrelativeOptions
#include "pipeline/param_table.h"
#include "pose_graph.h"  // afpcp::MapOptions: the map is assembled as afpcp's

namespace agrimap::phasecorr {

// Stage 1 (Sec. 2.1, 3.3.1): readings outside [range_min, range_max] or outside the field of
// view are dropped. SICK TiM310: 0.05-4 m; of its 270 deg the paper used the 180 deg ahead.
struct RangeFilterOptions {
  double range_min = 0.05;  // [m]
  double range_max = 4.0;   // [m]
  double fov = M_PI;        // [rad] centred on the sensor's +x
};

// Stage 2 (Sec. 3.2): per side of the lane, the readings whose lateral distance lies between
// the 1st and 5th sextile (the central `share` of them) are kept; the others, mostly hits on
// the neighbouring row, are dropped.
struct RowFilterOptions {
  bool enabled = true;
  double share = 4.0 / 6.0;  // kept share around the median, 1st to 5th sextile
};

// How the rotation between two scans is measured from the angle x range images: the whole
// image (the paper, Eqs. 7, 9), or its left and right halves each on their own, averaged
// (ours: a forward step turns the two sides' readings in opposite directions).
enum class RotationMethod { kAngleRange, kSides };

// Stage 3 (Sec. 3.3.1): the two rasters. The paper's translation image is 1024 x 1024 at a
// stated 0.07 m, which would span 72 m; a 4 m scan needs 8 m across. 1024 px at 0.01 m keeps
// a 4 m scan inside the image less its 100 px crop border (4.12 m).

struct ImageOptions {
  RotationMethod rotation = RotationMethod::kAngleRange;
  int translation_size = 1024;  // [px] square Cartesian image (the paper's)
  double cell_size = 0.01;      // [m/px]
  int rotation_size = 270;      // [px] angle x range image, rows span 270 deg
  int dilation = 1;             // [px] radius of the square kernel (2 r + 1 a side); 0 = none
  double range_max = 4.0;       // [m] the rotation image's range axis (the filter's range_max)
};

// What a frame whose registration is rejected (low response) assumes: the previous motion
// repeated, rotation included (ours, default), or its translation without rotation (ours: a
// robot in a row's run-out, where the scan is empty, most likely drives straight).
enum class RejectMotion { kRepeat, kStraight };

// Stage 4 (Sec. 3.1, 3.3.2): phase correlation of the reference against the current image
// whose border of `crop` px is zeroed (cropped and zero-padded to the same size).
struct CorrelationOptions {
  bool hanning = true;
  int crop = 100;              // [px] per side, translation image (the paper's)
  double min_response = 0.02;  // peak response below this is reported and not used
  RejectMotion reject_motion = RejectMotion::kRepeat;
  bool derotate = false;    // rotate the current scan by the found rotation first
  int passes = 1;           // rotation then translation, repeated with the current scan
                            // moved back by the found translation (paper: 1)
  double max_shift = 0.25;  // [m] peak searched within this of the predicted translation
  double max_rotation = 10 * M_PI / 180;  // [rad] and of the predicted rotation
  double keyframe_distance = 0;  // [m] register against a keyframe until this far; 0 = paper
  double keyframe_angle = 0;     // [rad] or until this much rotation
};

// What the registration reads: both images are remade when a scan is derotated.
struct RegistrationOptions {
  ImageOptions images;
  CorrelationOptions correlation;
};

enum class Integration { kPaper, kWorldFrame };

// The optional stage (not in the paper): each integrated pose refined against a local
// map of the previous scans, so that the per-pair noise is not summed. `none` = the paper.
enum class Refinement { kNone, kCeres, kCorrelativeCeres };
struct RefinementOptions {
  Refinement mode = Refinement::kNone;
  int window = 100;               // scans in the local map (the last ones at least `spacing` apart)
  double spacing = 0.0;           // [m] between the scans drawn into the local map; 0 = every scan
  double resolution = 0.05;       // [m/cell] of the local map
  double hit_probability = 0.55;  // of the local map (Cartographer's local submap values)
  double miss_probability = 0.49;
  afpcp::CeresMatchOptions ceres;         // weights: occupied 1, x/y 10, yaw 40
  afpcp::CorrelativeOptions correlative;  // window before Ceres in `correlative_ceres`
};

// Stage 5 (Eqs. 10-12): the paper sums the shifts as measured in the sensor frame; world_frame
// rotates each shift by the heading before adding it. Then the optional refinement.
struct IntegrationOptions {
  Integration mode = Integration::kWorldFrame;
  RefinementOptions refine;
};

struct Config {
  RangeFilterOptions range;
  RowFilterOptions rows;
  RegistrationOptions registration;
  IntegrationOptions integration;
  afpcp::MapOptions map;
};

std::shared_ptr<const pipeline::ParamTable<Config>> param_table();

}  // namespace agrimap::phasecorr
