// A binary little-endian PLY writer for PointCloudFrame that gives the bytes PCL's
// PLYWriter::writeBinary gives (the header, red green blue alpha when the frame has colour,
// x y z intensity ring time, an empty face element and PCL's camera element), at disk speed:
// PCL's writer makes one stream call per value (16 MB/s on 13 M points), this one copies the
// points into a block buffer of 1 M points and writes it at once (docs/benchmarks/uav.md).
#pragma once

#include <string>

#include "model/cloud.h"
#include "model/expected.h"

namespace agrimap::io {

// Writes `frame` (cloud not null) to `path` as it is (no temporary file: the caller's
// write_atomically makes one); errors name the file.
Status write_ply_binary(const std::string& path, const PointCloudFrame& frame);

}  // namespace agrimap::io
