// 2D laser logs (CARMEN .log/.log.gz, BreezySLAM .dat) as datasets. The logs are small text
// files (a few MB), so they are parsed whole at open; streams are then served from memory.
#pragma once

#include <atomic>
#include <memory>
#include <string>
#include <vector>

#include "io/dataset.h"
#include "model/laser_scan.h"
#include "model/odometry.h"

namespace agrimap::io {

// What a laser log holds. Stream names: "scan" (LaserScan), "reference_pose" (type "Pose2D",
// StampedPose2 products: the corrected pose of CARMEN FLASER lines), "odom" (Odometry, only
// when the log's odometry is not all zeros).
struct LaserLog {
  std::string format;  // "carmen", "breezyslam"
  std::vector<LaserScan> scans;
  std::vector<StampedPose2> reference;  // [m], [rad] in the log's world frame
  std::vector<Odometry> odometry;
  // True when the file's timestamps were unusable (all zero, or too coarse to order the
  // scans) and each message's stamp is its line number in the file [s] instead.
  bool synthetic_stamps = false;
  std::vector<std::string> warnings;  // skipped lines, truncation ...; each names the file
};

// Replaces stamps by line numbers when fewer than half the scans have increasing stamps.
// `scan_lines` / `odom_lines`: the file line of each scan (and reference pose) and odometry.
void repair_stamps(LaserLog& log, const std::vector<std::size_t>& scan_lines,
                   const std::vector<std::size_t>& odom_lines);

class LaserLogDataset : public Dataset {
 public:
  // Parses a CARMEN (.log, .log.gz, .gz) or BreezySLAM (.dat) file; errors name the file.
  static Expected<std::shared_ptr<Dataset>> open(const std::string& path);
  std::string format() const override { return log_.format; }
  std::vector<StreamInfo> streams() const override;
  double stamp(const std::string& stream, std::size_t index) const override;
  // The log's warnings go to `ctx` once, with the first read.
  Expected<pipeline::Product> read(const std::string& stream, std::size_t index,
                                   pipeline::Context& ctx) override;
  const LaserLog& log() const { return log_; }

 private:
  LaserLogDataset(std::string path, LaserLog log)
      : Dataset(std::move(path)), log_(std::move(log)) {}
  LaserLog log_;
  std::atomic<bool> warned_{false};
};

}  // namespace agrimap::io
