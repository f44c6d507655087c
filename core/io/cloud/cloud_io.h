// Point-cloud files through PCL (PCD ascii/binary/binary_compressed, PLY) and KITTI .bin.
// Kept out of widely included headers: only this pair includes PCL's I/O.
#pragma once

#include <string>

#include "model/cloud.h"
#include "model/expected.h"

namespace agrimap::io {

// Reads x y z and, where present, intensity ring time; records the fields found. NaN points
// are dropped and counted in `dropped` when it is not null.
Expected<PointCloudFrame> read_cloud_file(const std::string& path, std::size_t* dropped = nullptr);
// KITTI velodyne .bin: float32 x y z reflectance per point.
Expected<PointCloudFrame> read_kitti_bin(const std::string& path);
// Writes binary PCD (or PLY by extension) through a temporary file and a rename, so a failed
// write leaves an existing file untouched.
Status write_cloud_file(const std::string& path, const PointCloudFrame& frame);

}  // namespace agrimap::io
