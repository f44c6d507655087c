#include "config.h"

#include <vector>

namespace agrimap::phasecorr {

using pipeline::Issue;

namespace {

using C = Config;
using K = CorrelationOptions;
using R = RegistrationOptions;

void declare_filters(pipeline::ParamTable<Config>& t) {
  t.param("range_min", "Minimum range")
      .range(0.0, 100.0)
      .unit("m")
      .help("Closer readings are dropped (SICK TiM310: 0.05).")
      .bind(&C::range, &RangeFilterOptions::range_min);
  t.param("range_max", "Maximum range")
      .range(0.1, 100.0)
      .unit("m")
      .help("Farther readings are dropped; the rotation image spans 0 to this range (TiM310: 4).")
      .bind(&C::range, &RangeFilterOptions::range_max)
      .bind(&C::registration, &R::images, &ImageOptions::range_max);
  t.param("fov", "Field of view")
      .range(10.0, 360.0)
      .degrees()
      .help("Readings within half of this either side of straight ahead are kept (paper: 180).")
      .bind(&C::range, &RangeFilterOptions::fov);
  t.param("row_filter", "Neighbour-row filter")
      .help("Per side, drop the readings far from the median lateral distance (Sec. 3.2).")
      .bind(&C::rows, &RowFilterOptions::enabled);
  t.param("row_filter_share", "Row filter share")
      .range(0.1, 1.0)
      .help("Share of each side's readings kept around the median (1st to 5th sextile: 0.667).")
      .bind(&C::rows, &RowFilterOptions::share);
}

void declare_images(pipeline::ParamTable<Config>& t) {
  t.param("image_size", "Translation image size")
      .range(64, 4096)
      .unit("px")
      .help("Side of the square Cartesian image (paper: 1024).")
      .bind(&C::registration, &R::images, &ImageOptions::translation_size);
  t.param("cell_size", "Cell size")
      .range(0.001, 0.5)
      .unit("m")
      .help("Translation image resolution; 0.01 m keeps a 4 m scan inside 1024 px less the crop.")
      .bind(&C::registration, &R::images, &ImageOptions::cell_size);
  t.param("rotation_size", "Rotation image size")
      .range(32, 2048)
      .unit("px")
      .help("Side of the angle x range image; its rows span 270 deg (paper: 270).")
      .bind(&C::registration, &R::images, &ImageOptions::rotation_size);
  t.param("rotation_method", "Rotation from")
      .choices({"angle_range", "sides"})  // RotationMethod's order
      .help(
          "'angle_range': one correlation of the angle x range images (the paper); 'sides': "
          "their left and right halves each, averaged, so that a forward step (which turns "
          "the two sides' readings in opposite directions) is not taken for a rotation.")
      .bind(&C::registration, &R::images, &ImageOptions::rotation);
  t.param("dilation", "Dilation")
      .range(0, 15)
      .unit("px")
      .help("Radius of the square dilation of both images, so near readings overlap (0 = none).")
      .bind(&C::registration, &R::images, &ImageOptions::dilation);
}

void declare_correlation(pipeline::ParamTable<Config>& t) {
  t.param("hanning", "Hanning window")
      .help("Weight the images by a Hanning window before the FFT.")
      .bind(&C::registration, &R::correlation, &K::hanning);
  t.param("crop", "Template crop")
      .range(0, 1000)
      .unit("px")
      .help("Border of the current translation image zeroed before correlating (paper: 100).")
      .bind(&C::registration, &R::correlation, &K::crop);
  t.param("min_response", "Minimum response")
      .range(0.0, 1.0)
      .help("A correlation peak below this is reported and the previous motion used instead.")
      .bind(&C::registration, &R::correlation, &K::min_response);
  t.param("reject_motion", "Motion of a rejected frame")
      .choices({"repeat", "straight"})  // RejectMotion's order
      .help(
          "A frame below min_response repeats the previous motion ('repeat'), or its "
          "translation without its rotation ('straight': an empty scan past a row's end would "
          "otherwise keep turning by the last noisy rotation).")
      .bind(&C::registration, &R::correlation, &K::reject_motion);
  t.param("derotate", "Derotate before translating")
      .help("Rotate the current scan by the found rotation before its translation image is made.")
      .bind(&C::registration, &R::correlation, &K::derotate);
  t.param("passes", "Passes")
      .range(1, 5)
      .help(
          "1 = the paper: rotation, then translation. Each further pass re-measures the "
          "rotation on the current scan moved back by the translation found (a sideways "
          "move also turns the angle x range image), then the translation again.")
      .bind(&C::registration, &R::correlation, &K::passes);
  t.param("max_shift", "Maximum shift")
      .range(0.01, 5.0)
      .unit("m")
      .help(
          "The peak is searched within this of the previous frame's pose; below half "
          "the plant spacing a row moved by one plant cannot be mistaken for no motion.")
      .bind(&C::registration, &R::correlation, &K::max_shift);
  t.param("max_rotation", "Maximum rotation")
      .range(0.5, 135.0)
      .degrees()
      .help("The rotation peak is searched within this of the predicted rotation.")
      .bind(&C::registration, &R::correlation, &K::max_rotation);
  t.param("keyframe_distance", "Keyframe distance")
      .range(0.0, 10.0)
      .unit("m")
      .help("Register against the last keyframe until this far from it; 0 = every previous scan.")
      .bind(&C::registration, &R::correlation, &K::keyframe_distance);
  t.param("keyframe_angle", "Keyframe angle")
      .range(0.0, 90.0)
      .degrees()
      .help("... or until this much rotation from it.")
      .bind(&C::registration, &R::correlation, &K::keyframe_angle);
  t.param("integration", "Integration")
      .choices({"paper", "world_frame"})  // Integration's order
      .help(
          "'paper' sums the shifts as measured (Eqs. 10-12); 'world_frame' rotates each by the "
          "heading first.")
      .bind(&C::integration, &IntegrationOptions::mode);
}

void declare_refinement(pipeline::ParamTable<Config>& t) {
  using F = RefinementOptions;
  using afpcp::CeresMatchOptions;
  using afpcp::CorrelativeOptions;
  t.param("refine", "Refinement")
      .choices({"none", "ceres", "correlative_ceres"})  // Refinement's order
      .help(
          "Not in the paper: each pose refined against a local map of the previous scans by "
          "afpcp's Ceres matcher ('ceres'), or its correlative search then Ceres "
          "('correlative_ceres'); 'none' = the paper.")
      .bind(&C::integration, &IntegrationOptions::refine, &F::mode);
  t.param("refine_window", "Refinement window")
      .range(1, 5000)
      .unit("scans")
      .help("Previous scans drawn into the local map.")
      .bind(&C::integration, &IntegrationOptions::refine, &F::window);
  t.param("refine_spacing", "Refinement scan spacing")
      .range(0.0, 5.0)
      .unit("m")
      .help("Only scans at least this far apart are drawn into the local map (0 = every scan).")
      .bind(&C::integration, &IntegrationOptions::refine, &F::spacing);
  t.param("refine_resolution", "Refinement map resolution")
      .range(0.01, 0.5)
      .unit("m")
      .help("Cell size of the local map.")
      .bind(&C::integration, &IntegrationOptions::refine, &F::resolution);
  t.param("refine_translation_weight", "Refinement translation weight")
      .range(0.0, 1e4)
      .help("Ceres weight holding x, y at the phase-correlation pose.")
      .bind(&C::integration, &IntegrationOptions::refine, &F::ceres,
            &CeresMatchOptions::translation_weight);
  t.param("refine_rotation_weight", "Refinement rotation weight")
      .range(0.0, 1e4)
      .help("Ceres weight holding the yaw at its start.")
      .bind(&C::integration, &IntegrationOptions::refine, &F::ceres,
            &CeresMatchOptions::rotation_weight);
  t.param("refine_linear_window", "Refinement linear window")
      .range(0.0, 1.0)
      .unit("m")
      .help("Correlative search +- in x and y ('correlative_ceres').")
      .bind(&C::integration, &IntegrationOptions::refine, &F::correlative,
            &CorrelativeOptions::linear_window);
  t.param("refine_angular_window", "Refinement angular window")
      .range(0.0, 45.0)
      .degrees()
      .help("Correlative search +- in yaw ('correlative_ceres').")
      .bind(&C::integration, &IntegrationOptions::refine, &F::correlative,
            &CorrelativeOptions::angular_window);
}

void declare_map(pipeline::ParamTable<Config>& t) {
  using afpcp::MapOptions;
  t.param("map_resolution", "Map resolution")
      .range(0.01, 1.0)
      .unit("m")
      .help("Cell size of the occupancy grid.")
      .bind(&C::map, &MapOptions::resolution);
  t.param("map_hit_probability", "Map hit probability")
      .range(0.5, 0.99)
      .help("Occupancy a hit gives an unknown cell.")
      .bind(&C::map, &MapOptions::hit_probability);
  t.param("map_miss_probability", "Map miss probability")
      .range(0.01, 0.5)
      .help("Occupancy a miss gives an unknown cell.")
      .bind(&C::map, &MapOptions::miss_probability);
}

std::vector<Issue> cross_check(const Config& c) {
  std::vector<Issue> out;
  if (c.range.range_min >= c.range.range_max) {
    out.push_back({"range_max", "range_max must be greater than range_min"});
  }
  if (2 * c.registration.correlation.crop >= c.registration.images.translation_size) {
    out.push_back({"crop", "crop must be less than half of image_size"});
  }
  if (c.map.miss_probability >= c.map.hit_probability) {
    out.push_back(
        {"map_miss_probability", "map_miss_probability must be below map_hit_probability"});
  }
  return out;
}

}  // namespace

std::shared_ptr<const pipeline::ParamTable<Config>> param_table() {
  auto t = std::make_shared<pipeline::ParamTable<Config>>();
  declare_filters(*t);
  declare_images(*t);
  declare_correlation(*t);
  declare_refinement(*t);
  declare_map(*t);
  t->check(cross_check);
  return t;
}

}  // namespace agrimap::phasecorr
