// CARMEN robot logs (plain or gzip'ed). Hand-written: no Debian package reads CARMEN logs
// (CARMEN itself is not packaged, and its reader is tied to its IPC message structs).
#pragma once

#include <string>

#include "io/laser_logs/laser_log_dataset.h"

namespace agrimap::io {

// FLASER and ROBOTLASER1 lines -> scans (FLASER beams span the front 180 deg from -90 deg,
// 1 deg apart for 180/181 beams, 0.5 deg for 360/361); the FLASER pose -> reference poses;
// ODOM lines -> odometry when any pose is non-zero. Stamps are the ipc_timestamp [s].
// Malformed lines are skipped and counted in the warnings; a file with no scan is an error.
Expected<LaserLog> read_carmen_log(const std::string& path);

}  // namespace agrimap::io
