// The phase-correlation SLAM of Lepej & Rakun 2016 on a planar LaserScan stream, no odometry:
//   range_filter -> row_filter -> images -> registration -> integration | trajectory, map
// Products: filtered_scan, row_scan (LaserScan, dropped readings NaN), scan_images
// (ScanImages), translation_image, rotation_image (GrayImage), registration
// (FrameRegistration), reference_translation_image, reference_rotation_image (GrayImage: the
// reference the frame was registered against), translation_surface, rotation_surface
// (GrayImage, the peak marked),
// pose (Pose3), scan_map (PointCloudFrame in the map frame), track (TrackPtr),
// trajectory (Trajectory), map (OccupancyGrid).
#pragma once

#include <memory>

#include "config.h"
#include "pipeline/pipeline.h"
#include "registration.h"

namespace agrimap::phasecorr {

// One frame's registration as the integration reads it.
struct FrameRegistration {
  Registration registration;       // against the reference; identity for the first frame
  Pose2 relative;                  // used: the registration's, or the previous step repeated
  bool first = false;              // no reference yet: this frame starts the track
  bool fallback = false;           // rejected: `relative` is the previous motion repeated
  bool becomes_reference = false;  // the next frames are registered against this one
};

std::shared_ptr<const pipeline::PipelineDef> make_phasecorr_pipeline();

}  // namespace agrimap::phasecorr
