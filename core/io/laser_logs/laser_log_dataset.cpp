#include "io/laser_logs/laser_log_dataset.h"

#include <filesystem>

#include "io/file_key.h"
#include "io/laser_logs/breezyslam_dat.h"
#include "io/laser_logs/carmen_log.h"
#include "pipeline/hash.h"

namespace agrimap::io {
namespace {

template <class T>
StreamInfo info_of(const std::string& name, const std::string& type, const std::vector<T>& v) {
  StreamInfo s{name, type, v.size(), 0.0, 0.0, true};
  if (!v.empty()) {
    s.first_stamp = v.front().stamp;
    s.last_stamp = v.back().stamp;
  }
  return s;
}

}  // namespace

void repair_stamps(LaserLog& log, const std::vector<std::size_t>& scan_lines,
                   const std::vector<std::size_t>& odom_lines) {
  std::size_t increasing = 0;
  for (std::size_t i = 1; i < log.scans.size(); ++i) {
    increasing += log.scans[i].stamp > log.scans[i - 1].stamp ? 1 : 0;
  }
  if (log.scans.size() < 2 || 2 * increasing >= log.scans.size() - 1) return;
  log.synthetic_stamps = true;
  for (std::size_t i = 0; i < log.scans.size(); ++i) {
    log.scans[i].stamp = static_cast<double>(scan_lines[i]);
    if (i < log.reference.size()) log.reference[i].stamp = log.scans[i].stamp;
  }
  for (std::size_t i = 0; i < log.odometry.size(); ++i) {
    log.odometry[i].stamp = static_cast<double>(odom_lines[i]);
  }
}

Expected<std::shared_ptr<Dataset>> LaserLogDataset::open(const std::string& path) {
  auto key = quick_file_key(path);
  if (!key.ok()) return Error{key.error()};
  std::string ext = std::filesystem::path(path).extension().string();
  for (auto& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  auto log = ext == ".dat" ? read_breezyslam_dat(path) : read_carmen_log(path);
  if (!log.ok()) return Error{log.error()};
  std::shared_ptr<LaserLogDataset> ds(new LaserLogDataset(path, std::move(*log)));
  ds->content_key_ = *key;
  return std::shared_ptr<Dataset>(ds);
}

std::vector<StreamInfo> LaserLogDataset::streams() const {
  std::vector<StreamInfo> out{info_of("scan", "LaserScan", log_.scans)};
  if (!log_.reference.empty()) out.push_back(info_of("reference_pose", "Pose2D", log_.reference));
  if (!log_.odometry.empty()) out.push_back(info_of("odom", "Odometry", log_.odometry));
  return out;
}

double LaserLogDataset::stamp(const std::string& stream, std::size_t i) const {
  if (stream == "scan" && i < log_.scans.size()) return log_.scans[i].stamp;
  if (stream == "reference_pose" && i < log_.reference.size()) return log_.reference[i].stamp;
  if (stream == "odom" && i < log_.odometry.size()) return log_.odometry[i].stamp;
  return 0.0;
}

Expected<pipeline::Product> LaserLogDataset::read(const std::string& stream, std::size_t i,
                                                  pipeline::Context& ctx) {
  if (!warned_.exchange(true)) {
    for (const auto& w : log_.warnings) ctx.warn(w);
  }
  pipeline::Hasher h;
  h.add(content_key_).add(stream).add(static_cast<std::uint64_t>(i));
  const auto key = h.digest();
  if (stream == "scan" && i < log_.scans.size()) return pipeline::Product::make(log_.scans[i], key);
  if (stream == "reference_pose" && i < log_.reference.size()) {
    return pipeline::Product::make(log_.reference[i], key);
  }
  if (stream == "odom" && i < log_.odometry.size()) {
    return pipeline::Product::make(log_.odometry[i], key);
  }
  return Error{path() + ": no message " + std::to_string(i) + " on stream '" + stream + "'"};
}

}  // namespace agrimap::io
