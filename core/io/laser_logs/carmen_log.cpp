#include "io/laser_logs/carmen_log.h"

#include <zlib.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <memory>

namespace agrimap::io {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr std::size_t kMaxBeams = 100000;  // guards a corrupt count

// Whitespace-separated fields of one line; numbers parse strictly.
struct Fields {
  std::vector<const char*> tok;
  explicit Fields(char* line) {
    for (char* t = std::strtok(line, " \t\r\n"); t; t = std::strtok(nullptr, " \t\r\n")) {
      tok.push_back(t);
    }
  }
  bool num(std::size_t i, double* out) const {
    if (i >= tok.size()) return false;
    char* end = nullptr;
    *out = std::strtod(tok[i], &end);
    return end != tok[i] && *end == '\0';
  }
};

Odometry planar_odometry(double stamp, double x, double y, double theta, double tv, double rv) {
  Odometry o;
  o.stamp = stamp;
  o.position = {x, y, 0.0};
  o.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitZ()));
  o.linear_velocity = {tv, 0.0, 0.0};
  o.angular_velocity = {0.0, 0.0, rv};
  return o;
}

// Reads ranges f[first .. first+n) into scan; false when a field is missing or not a number.
bool read_ranges(const Fields& f, std::size_t first, std::size_t n, LaserScan* scan) {
  scan->ranges.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    double r = 0.0;
    if (!f.num(first + i, &r)) return false;
    scan->ranges[i] = static_cast<float>(r);
  }
  return true;
}

}  // namespace

Expected<LaserLog> read_carmen_log(const std::string& path) {
  std::unique_ptr<gzFile_s, int (*)(gzFile)> gz(gzopen(path.c_str(), "rb"), gzclose);
  if (!gz) return Error{path + ": cannot open"};
  LaserLog log;
  log.format = "carmen";
  std::vector<std::size_t> scan_lines, odom_lines;
  std::size_t line_no = 0, skipped = 0;
  bool odom_nonzero = false;
  std::string line;
  std::vector<char> buf(1 << 16);
  while (true) {
    line.clear();
    bool got = false;
    while (gzgets(gz.get(), buf.data(), static_cast<int>(buf.size()))) {
      got = true;
      line += buf.data();
      if (!line.empty() && line.back() == '\n') break;
    }
    if (!got) break;
    ++line_no;
    Fields f(line.data());
    if (f.tok.empty() || f.tok[0][0] == '#') continue;
    const std::string kind = f.tok[0];
    double v[12] = {};
    if (kind == "FLASER") {
      double n = 0.0;
      if (!f.num(1, &n) || n < 1 || n > kMaxBeams || f.tok.size() < 2 + std::size_t(n) + 7) {
        ++skipped;
        continue;
      }
      const std::size_t beams = static_cast<std::size_t>(n), p = 2 + beams;
      LaserScan scan;
      bool ok = read_ranges(f, 2, beams, &scan);
      for (int k = 0; k < 7 && ok; ++k) ok = f.num(p + k, &v[k]);
      if (!ok) {
        ++skipped;
        continue;
      }
      scan.stamp = v[6];
      scan.frame_id = "laser";
      scan.angle_min = -kPi / 2;
      scan.angle_increment = kPi / static_cast<double>(beams % 2 ? beams - 1 : beams);
      scan.range_max = 81.0;  // SICK LMS: 81.9 m means no return
      log.scans.push_back(std::move(scan));
      log.reference.push_back({v[6], {v[0], v[1], v[2]}});
      scan_lines.push_back(line_no);
    } else if (kind == "ROBOTLASER1") {
      // type start_angle fov resolution max_range accuracy remission_mode n r[n] m rem[m]
      // laser_x laser_y laser_theta robot_x robot_y robot_theta tv rv fsd ssd turn ts host lts
      double n = 0.0, m = 0.0;
      bool ok = f.num(8, &n) && n >= 1 && n <= kMaxBeams;
      for (int k = 0; k < 5 && ok; ++k) ok = f.num(2 + k, &v[k]);
      ok = ok && f.num(9 + std::size_t(n), &m) && m >= 0 && m <= kMaxBeams;
      LaserScan scan;
      // Casting a negative or huge m is undefined: only when the checks above passed.
      const std::size_t beams = ok ? std::size_t(n) : 0, p = 10 + beams + (ok ? std::size_t(m) : 0);
      ok = ok && read_ranges(f, 9, beams, &scan);
      double pose[12] = {};
      for (int k = 0; k < 12 && ok; ++k) ok = f.num(p + k, &pose[k]);
      if (!ok) {
        ++skipped;
        continue;
      }
      scan.stamp = pose[11];
      scan.frame_id = "laser";
      scan.angle_min = v[0];
      scan.angle_increment = v[2];
      scan.range_max = v[3];
      log.scans.push_back(std::move(scan));
      log.reference.push_back({pose[11], {pose[0], pose[1], pose[2]}});
      scan_lines.push_back(line_no);
    } else if (kind == "ODOM") {
      bool ok = true;
      for (int k = 0; k < 7 && ok; ++k) ok = f.num(1 + k, &v[k]);
      if (!ok) {
        ++skipped;
        continue;
      }
      odom_nonzero = odom_nonzero || v[0] != 0.0 || v[1] != 0.0 || v[2] != 0.0;
      log.odometry.push_back(planar_odometry(v[6], v[0], v[1], v[2], v[3], v[4]));
      odom_lines.push_back(line_no);
    }
  }
  int errnum = Z_OK;
  const char* zmsg = gzerror(gz.get(), &errnum);
  if (errnum != Z_OK && errnum != Z_STREAM_END) {
    if (log.scans.empty()) return Error{path + ": unreadable (" + zmsg + ")"};
    log.warnings.push_back(path + ": read stopped at line " + std::to_string(line_no) + " (" +
                           zmsg + "); the rest of the file is lost");
  }
  if (skipped) {
    log.warnings.push_back(path + ": skipped " + std::to_string(skipped) + " malformed lines");
  }
  if (log.scans.empty()) return Error{path + ": no FLASER or ROBOTLASER1 scan in the file"};
  if (!odom_nonzero) {
    log.odometry.clear();
    odom_lines.clear();
  }
  repair_stamps(log, scan_lines, odom_lines);
  if (log.synthetic_stamps) {
    log.warnings.push_back(path + ": timestamps unusable; stamps are line numbers");
  }
  return log;
}

}  // namespace agrimap::io
