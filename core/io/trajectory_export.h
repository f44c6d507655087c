// Trajectory -> text files for tools outside agrimap: TUM (with provenance as '#' comments,
// which TUM readers such as evo skip) and CSV with a header row for spreadsheets and pandas.
#pragma once

#include <string>

#include "io/provenance.h"
#include "model/expected.h"
#include "model/trajectory.h"

namespace agrimap::io {

// "stamp,x,y,z,qx,qy,qz,qw,yaw" ([s], [m], unit quaternion of T_world_body, yaw about +z
// [rad]), one pose per line, shortest round-trip decimals.
std::string format_trajectory_csv(const Trajectory& trajectory);
// Both write atomically; errors name the file.
Status write_trajectory_csv(const Trajectory& trajectory, const std::string& path);
Status write_tum_with_provenance(const Trajectory& trajectory, const std::string& path,
                                 const ExportProvenance& provenance);

}  // namespace agrimap::io
