#include "pipelines.h"

#include <cmath>
#include <cstdio>

#include "geometry2d.h"
#include "model/cloud.h"
#include "model/laser_scan.h"
#include "model/planar_cloud.h"
#include "refine.h"
#include "scan_filter.h"
#include "scan_images.h"
#include "track.h"

namespace agrimap::phasecorr {

using pipeline::Context;
using pipeline::InputSpec;
using pipeline::PipelineBuilder;
using pipeline::StepDef;
using pipeline::StepIO;

namespace {

// What the registration step carries from frame to frame.
struct RegistrationState {
  ScanImages reference;
  ScanSpectra spectra;  // the reference's, made when it was the current scan
  Pose2 last_relative;  // T_reference_previous
  Pose2 last_step;      // T_previous_current of the previous frame (repeated when rejected)
  std::size_t rejected = 0;
};
using RegistrationStatePtr = std::shared_ptr<const RegistrationState>;

// For the step cache: the spectra (the images are the `images` step's products).
std::size_t product_bytes(const RegistrationStatePtr& state) {
  std::size_t bytes = sizeof(RegistrationState);
  if (!state) return bytes;
  const ScanSpectra& s = state->spectra;
  for (const cv::Mat* m : {&s.translation, &s.rotation[0], &s.rotation[1]}) {
    bytes += m->total() * m->elemSize();
  }
  if (s.cropped.data != s.translation.data) bytes += s.cropped.total() * s.cropped.elemSize();
  return bytes;
}

constexpr std::size_t kRejectionsLogged = 3;

std::string percent(std::size_t part, std::size_t whole) {
  char s[16];
  std::snprintf(s, sizeof s, "%.1f %%", whole ? 100.0 * part / whole : 0.0);
  return s;
}

Status run_range_filter(const RangeFilterOptions& o, StepIO& io, Context&) {
  FilterResult r = filter_range(io.require<LaserScan>("scan"), o);
  io.output("filtered_scan", std::move(r.scan));
  return {};
}

Status run_row_filter(const RowFilterOptions& o, StepIO& io, Context& ctx) {
  FilterResult r = filter_neighbour_rows(io.require<LaserScan>("filtered_scan"), o);
  if (r.removed > 0) {
    ctx.debug("row filter: removed " + std::to_string(r.removed) + " of " +
              std::to_string(r.removed + r.kept) + " readings");
  }
  io.output("row_scan", std::move(r.scan));
  return {};
}

Status run_images(const ImageOptions& o, StepIO& io, Context&) {
  const auto& scan = io.require<LaserScan>("row_scan");
  ScanImages s;
  s.points = scan_points(scan);
  s.translation = translation_image(s.points, o);
  s.rotation = rotation_image(s.points, o);
  io.output("translation_image", to_gray_image(s.translation, "translation image (x right, y up)"));
  io.output("rotation_image",
            to_gray_image(s.rotation, "rotation image (angle down, range right)"));
  io.output("scan_images", std::move(s));
  return {};
}

bool exceeds(const Pose2& p, const CorrelationOptions& o) {
  const double d = std::hypot(p.x, p.y);
  return o.keyframe_distance <= 0.0 || d >= o.keyframe_distance ||
         (o.keyframe_angle > 0.0 && std::abs(p.yaw) >= o.keyframe_angle);
}

Status run_registration(const RegistrationOptions& o, StepIO& io, Context& ctx) {
  const auto& current = io.require<ScanImages>("scan_images");
  const auto* prev = io.state<RegistrationStatePtr>("registration_state");
  auto next = std::make_shared<RegistrationState>();
  ScanSpectra spectra = current_spectra(current, o.images, o.correlation);
  FrameRegistration f;
  if (!prev || !*prev) {
    f.first = f.becomes_reference = true;
    f.registration.accepted = true;
    // nothing to correlate with yet
    for (const char* name : {"translation_surface", "rotation_surface",
                             "reference_translation_image", "reference_rotation_image"}) {
      io.output(name, GrayImage{});
    }
  } else {
    const RegistrationState& st = **prev;
    // The search is centred on the previous frame's pose (no velocity: a wrong step would
    // otherwise move the next window by as much again); a rejected frame repeats the step.
    f.registration =
        register_scan(st.spectra, current, spectra, o.images, o.correlation, st.last_relative);
    const Pose2 repeated = o.correlation.reject_motion == RejectMotion::kStraight
                               ? Pose2{st.last_step.x, st.last_step.y, 0.0}
                               : st.last_step;
    const Pose2 predicted = afpcp::compose(st.last_relative, repeated);
    next->rejected = st.rejected;
    if (f.registration.accepted) {
      f.relative = f.registration.relative;
      next->last_step = afpcp::compose(afpcp::inverse(st.last_relative), f.relative);
    } else {
      f.fallback = true;
      f.relative = predicted;
      next->last_step = repeated;
      if (++next->rejected <= kRejectionsLogged) {
        ctx.warn("frame " + std::to_string(io.frame()) + ": correlation response " +
                 std::to_string(f.registration.translation.response).substr(0, 6) + " (shift) / " +
                 std::to_string(f.registration.rotation.response).substr(0, 6) +
                 " (rotation) below min_response: the previous motion is repeated" +
                 (next->rejected == kRejectionsLogged ? " (further rejections are counted)" : ""));
      }
    }
    f.becomes_reference = f.fallback || exceeds(f.relative, o.correlation);
    const int reduce = std::max(1, current.translation.cols / 128);
    // The pair the operator compares: the reference's images beside the current ones.
    io.output("reference_translation_image",
              to_gray_image(st.reference.translation, "reference translation image"));
    io.output("reference_rotation_image",
              to_gray_image(st.reference.rotation, "reference rotation image"));
    io.output("translation_surface",
              correlation_surface(st.reference.translation, current.translation, 64, reduce,
                                  f.registration.translation,
                                  "translation correlation around zero shift (1/" +
                                      std::to_string(reduce) + " resolution)"));
    io.output("rotation_surface",
              correlation_surface(st.reference.rotation, current.rotation, 64, 1,
                                  f.registration.rotation, "rotation correlation around zero"));
  }
  if (f.becomes_reference) {
    next->reference = current;
    next->spectra = with_reference(std::move(spectra), current, o.correlation);
  } else {
    next->reference = (*prev)->reference;
    next->spectra = (*prev)->spectra;
    next->last_relative = f.relative;
  }
  io.output("registration", f);
  io.output("registration_state", RegistrationStatePtr(std::move(next)));
  return {};
}

Status run_integration(const IntegrationOptions& o, StepIO& io, Context&) {
  const auto& f = io.require<FrameRegistration>("registration");
  const auto& scan = io.require<LaserScan>("row_scan");
  const auto* prev = io.state<TrackPtr>("track");
  auto node = std::make_shared<TrackNode>();
  node->stamp = scan.stamp;
  node->points = std::make_shared<const std::vector<Eigen::Vector2d>>(scan_points(scan));
  node->accepted = !f.fallback;
  if (prev && *prev && !f.first) {
    node->previous = *prev;
    node->index = (*prev)->index + 1;
    node->rejected = (*prev)->rejected + (f.fallback ? 1 : 0);
    node->pose = integrate((*prev)->reference_pose, f.relative, o.mode);
    if (o.refine.mode != Refinement::kNone) {
      node->pose = refine_pose(*prev, *node->points, node->pose, o.refine).pose;
    }
  }
  node->reference_pose =
      f.becomes_reference || !prev || !*prev ? node->pose : (*prev)->reference_pose;
  io.output("pose", Pose3{scan.stamp, to_isometry(node->pose)});
  io.output("scan_map", planar_cloud(*node->points, node->pose, scan.stamp, "map"));
  io.output("track", TrackPtr(std::move(node)));
  return {};
}

Status run_trajectory(StepIO& io, Context& ctx) {
  const auto& track = io.require<TrackPtr>("track");
  if (!track) return Error{"no frame was integrated"};
  Trajectory t = track_trajectory(track);
  char path[32];
  std::snprintf(path, sizeof path, "%.2f", t.path_length());
  ctx.info(std::to_string(t.size()) + " frames, path " + path + " m, " +
           std::to_string(track->rejected) + " registrations below min_response (" +
           percent(track->rejected, t.size()) + ", the previous motion repeated)");
  io.output("trajectory", std::move(t));
  return {};
}

Status run_map(const afpcp::MapOptions& o, StepIO& io, Context& ctx) {
  const auto& track = io.require<TrackPtr>("track");
  io.output("map", track_map(track, o, ctx));
  return {};
}

void add_scan_steps(PipelineBuilder<Config>& b) {
  b.step(StepDef::per_frame("range_filter", "Range filter")
             .reads({"scan"})
             .writes({"filtered_scan"})
             .describe("Readings within [range_min, range_max] and the field of view ahead."),
         run_range_filter, &Config::range);
  b.step(StepDef::per_frame("row_filter", "Neighbour-row filter")
             .reads({"filtered_scan"})
             .writes({"row_scan"})
             .describe("Per side, the readings between the 1st and 5th sextile of lateral "
                       "distance (Sec. 3.2)."),
         run_row_filter, &Config::rows);
  b.step(StepDef::per_frame("images", "Scan images")
             .reads({"row_scan"})
             .writes({"scan_images", "translation_image", "rotation_image"})
             .describe("Dilated binary rasters: Cartesian (translation) and angle x range "
                       "(rotation), Eqs. 5-7."),
         run_images, &Config::registration, &RegistrationOptions::images);
}

}  // namespace

std::shared_ptr<const pipeline::PipelineDef> make_phasecorr_pipeline() {
  PipelineBuilder<Config> b("phasecorr", "Phase-correlation SLAM", param_table());
  b.description(
      "Lepej & Rakun's orchard and vineyard SLAM: consecutive laser scans rasterised and "
      "registered by FFT phase correlation, no odometry.");
  b.input(InputSpec::stream("scan", "LaserScan").describe("The planar laser scans."));
  add_scan_steps(b);
  b.step(StepDef::per_frame("registration", "Phase correlation")
             .reads({"scan_images"})
             .writes({"registration", "registration_state", "reference_translation_image",
                      "reference_rotation_image", "translation_surface", "rotation_surface"})
             .keeps_state()
             .describe("Rotation from the rotation images, then translation from the "
                       "(derotated) Cartesian images, by cv::phaseCorrelate."),
         run_registration, &Config::registration);
  b.step(StepDef::per_frame("integration", "Pose integration")
             .reads({"registration", "row_scan"})
             .writes({"track", "pose", "scan_map"})
             .keeps_state()
             .describe("The registrations summed into poses (Eqs. 10-12, or in the world frame), "
                       "optionally refined against a local map of the previous scans."),
         run_integration, &Config::integration);
  b.step_without_params(StepDef::batch("trajectory", "Trajectory")
                            .reads({"track"})
                            .writes({"trajectory"})
                            .describe("The integrated poses of every frame."),
                        run_trajectory);
  b.step(StepDef::batch("map", "Map")
             .reads({"track"})
             .writes({"map"})
             .describe("Every scan inserted at its pose into an occupancy grid."),
         run_map, &Config::map);
  b.exports({"trajectory", "map"});  // TUM + CSV; PGM + Nav2 YAML + GeoTIFF
  return b.build();
}

}  // namespace agrimap::phasecorr
