#include "io/trajectory_export.h"

#include <charconv>

#include "io/atomic_file.h"

namespace agrimap::io {
namespace {

void append_number(std::string* s, double v) {
  char buf[64];
  const auto [ptr, ec] = std::to_chars(buf, buf + sizeof(buf), v);
  s->append(buf, ec == std::errc() ? ptr : buf);
}

}  // namespace

std::string format_trajectory_csv(const Trajectory& trajectory) {
  std::string s = "stamp,x,y,z,qx,qy,qz,qw,yaw\n";
  for (const Pose3& p : trajectory.poses) {
    const Eigen::Vector3d t = p.position();
    const Eigen::Quaterniond q = p.orientation().normalized();
    const double values[9] = {
        p.stamp, t.x(), t.y(), t.z(), q.x(), q.y(), q.z(), q.w(), to_pose2(p.T_world_body).yaw};
    for (int i = 0; i < 9; ++i) {
      if (i) s += ',';
      append_number(&s, values[i]);
    }
    s += '\n';
  }
  return s;
}

Status write_trajectory_csv(const Trajectory& trajectory, const std::string& path) {
  return write_file_atomically(path, format_trajectory_csv(trajectory));
}

Status write_tum_with_provenance(const Trajectory& trajectory, const std::string& path,
                                 const ExportProvenance& provenance) {
  std::string text;
  text += provenance_comments(provenance, "# ");
  text += "# frame " + trajectory.frame_id + " body " + trajectory.child_frame_id + "\n";
  return write_file_atomically(path, text + format_tum(trajectory));
}

}  // namespace agrimap::io
