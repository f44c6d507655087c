#include "io/cloud/cloud_io.h"

#include <pcl/PCLPointCloud2.h>
#include <pcl/common/io.h>
#include <pcl/console/print.h>
#include <pcl/conversions.h>
#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "io/atomic_file.h"
#include "io/cloud/packed_colour.h"
#include "io/cloud/ply_writer.h"

namespace agrimap::io {
namespace {

// PCL prints its diagnostics ("Failed to find match for field 'ring'", header complaints) to
// stderr; agrimap reports every failure itself, with the file's name, so PCL stays quiet.
void quiet_pcl() { pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS); }

std::string lower_ext(const std::string& path) {
  std::string e = std::filesystem::path(path).extension().string();
  for (auto& c : e) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return e;
}

// PCL's PCDReader dereferences past the data on malformed or truncated files. Check the
// header and that the data section fits in the file before handing it over.
Status check_pcd(const std::string& path, pcl::PCLPointCloud2& header) {
  pcl::PCDReader reader;
  Eigen::Vector4f origin;
  Eigen::Quaternionf orientation;
  int version = 0, data_type = 0;
  unsigned int data_idx = 0;
  if (reader.readHeader(path, header, origin, orientation, version, data_type, data_idx) < 0) {
    return Error{path + ": not a readable PCD file (bad header)"};
  }
  if (header.fields.empty()) return Error{path + ": PCD header declares no fields"};
  const std::uint64_t points = std::uint64_t{header.width} * header.height;
  const std::uint64_t size = std::filesystem::file_size(path);
  const std::uint64_t need = points * header.point_step;
  if (data_type == 1 && data_idx + need > size) {
    return Error{path + ": truncated PCD (binary data needs " + std::to_string(need) +
                 " bytes, the file has " + std::to_string(size - data_idx) + ")"};
  }
  if (data_type == 2) {
    std::ifstream in(path, std::ios::binary);
    in.seekg(data_idx);
    std::uint32_t sizes[2] = {0, 0};
    in.read(reinterpret_cast<char*>(sizes), sizeof(sizes));
    if (!in || data_idx + 8 + std::uint64_t{sizes[0]} > size || sizes[1] != need) {
      return Error{path + ": truncated or corrupt binary_compressed PCD"};
    }
  }
  return {};
}

// The colour of every point from a packed `rgb` (float32 bits, PCL's convention) or `rgba`
// (uint32) field: 0x00RRGGBB in the low 24 bits. PCL's PLY reader packs `red green blue`
// properties into such a field. Empty when the cloud has neither.
std::vector<std::array<std::uint8_t, 3>> packed_colours(const pcl::PCLPointCloud2& blob) {
  std::vector<std::array<std::uint8_t, 3>> out;
  for (const auto& f : blob.fields) {
    if (!is_colour_field(f.name) || !is_packed_colour(f.datatype, f.count)) continue;
    if (f.offset + 4 > blob.point_step) return {};
    out.reserve(std::size_t{blob.width} * blob.height);
    for (std::uint32_t row = 0; row < blob.height; ++row) {
      for (std::uint32_t col = 0; col < blob.width; ++col) {
        out.push_back(
            unpack_colour(&blob.data[row * blob.row_step + col * blob.point_step + f.offset]));
      }
    }
    return out;
  }
  return out;
}

}  // namespace

Expected<PointCloudFrame> read_cloud_file(const std::string& path, std::size_t* dropped) {
  quiet_pcl();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return Error{path + ": no such file"};
  const std::string ext = lower_ext(path);
  pcl::PCLPointCloud2 blob;
  int rc = -1;
  // PCL prints its own diagnostics to stderr on malformed files; its return code is what we
  // report.
  if (ext == ".pcd") {
    if (auto s = check_pcd(path, blob); !s.ok()) return Error{s.error()};
    if (blob.width * blob.height == 0) {
      rc = 0;  // an empty cloud is valid; PCL refuses to read it
    } else {
      pcl::PCDReader reader;
      rc = reader.read(path, blob);
    }
  } else if (ext == ".ply") {
    pcl::PLYReader reader;
    rc = reader.read(path, blob);
  } else {
    return Error{path + ": unknown point-cloud extension '" + ext + "' (expected .pcd or .ply)"};
  }
  if (rc < 0) return Error{path + ": not a readable " + ext.substr(1) + " file"};
  bool has_xyz = false;
  PointCloudFrame frame;
  for (const auto& f : blob.fields) {
    frame.fields.push_back(f.name);
    has_xyz = has_xyz || f.name == "x";
  }
  if (!has_xyz) return Error{path + ": the cloud has no x/y/z fields"};
  auto cloud = std::make_shared<Cloud>();
  // Missing fields (intensity, ring, time) are left zero by fromPCLPointCloud2.
  pcl::fromPCLPointCloud2(blob, *cloud);
  auto rgb = packed_colours(blob);
  if (rgb.size() != cloud->size()) rgb.clear();
  std::size_t bad = 0;
  Cloud clean;
  clean.reserve(cloud->size());
  std::vector<std::array<std::uint8_t, 3>> clean_rgb;
  for (std::size_t i = 0; i < cloud->size(); ++i) {
    const auto& p = (*cloud)[i];
    if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)) {
      clean.push_back(p);
      if (!rgb.empty()) clean_rgb.push_back(rgb[i]);
    } else {
      ++bad;
    }
  }
  if (bad) {
    *cloud = std::move(clean);
    rgb = std::move(clean_rgb);
  }
  frame.rgb = std::move(rgb);
  cloud->is_dense = true;
  if (dropped) *dropped = bad;
  frame.frame_id = blob.header.frame_id.empty() ? "sensor" : blob.header.frame_id;
  frame.stamp = static_cast<double>(blob.header.stamp) * 1e-6;  // PCL stamps are [us]
  frame.cloud = std::move(cloud);
  return frame;
}

Expected<PointCloudFrame> read_kitti_bin(const std::string& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) return Error{path + ": cannot open"};
  const auto size = static_cast<std::size_t>(in.tellg());
  if (size % 16 != 0) {
    return Error{path + ": size " + std::to_string(size) +
                 " is not a multiple of 16 bytes (KITTI .bin is float32 x y z reflectance)"};
  }
  std::vector<float> raw(size / 4);
  in.seekg(0);
  in.read(reinterpret_cast<char*>(raw.data()), static_cast<std::streamsize>(size));
  if (!in) return Error{path + ": read error"};
  auto cloud = std::make_shared<Cloud>();
  cloud->reserve(size / 16);
  for (std::size_t i = 0; i + 3 < raw.size(); i += 4) {
    PointXYZIRT p;
    p.x = raw[i], p.y = raw[i + 1], p.z = raw[i + 2], p.intensity = raw[i + 3];
    p.ring = 0, p.time = 0.f;
    if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)) cloud->push_back(p);
  }
  PointCloudFrame frame;
  frame.frame_id = "velodyne";
  frame.fields = {"x", "y", "z", "intensity"};
  frame.cloud = std::move(cloud);
  return frame;
}

Status write_cloud_file(const std::string& path, const PointCloudFrame& frame) {
  quiet_pcl();
  if (!frame.cloud) return Error{path + ": no cloud to write"};
  const std::string ext = lower_ext(path);
  if (ext != ".pcd" && ext != ".ply") {
    return Error{path + ": unknown point-cloud extension '" + ext + "' (expected .pcd or .ply)"};
  }
  return write_atomically(path, [&](const std::string& tmp) -> Status {
    int rc = -1;
    if (frame.cloud->empty()) {
      // PCL refuses to write empty clouds; an empty map is still a valid product.
      std::ofstream out(tmp);
      out << "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\n"
             "FIELDS x y z intensity ring time\nSIZE 4 4 4 4 2 4\nTYPE F F F F U F\n"
             "COUNT 1 1 1 1 1 1\nWIDTH 0\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 0\n"
             "DATA ascii\n";
      rc = out ? 0 : -1;
    } else if (ext == ".ply") {
      // The bytes of PCL's PLYWriter::writeBinary (colour as red / green / blue / alpha
      // properties), ~20x faster (ply_writer.h).
      return write_ply_binary(tmp, frame);
    } else if (frame.has_rgb()) {
      // Colour goes out as PCL's packed `rgba` field next to the cloud's own fields, which our
      // reader and PCL's read back.
      pcl::PointCloud<pcl::RGB> colours;
      colours.resize(frame.cloud->size());
      for (std::size_t i = 0; i < colours.size(); ++i) {
        colours[i].r = frame.rgb[i][0], colours[i].g = frame.rgb[i][1];
        colours[i].b = frame.rgb[i][2], colours[i].a = 255;
      }
      colours.width = frame.cloud->width;  // resize() made it unorganised
      colours.height = frame.cloud->height;
      pcl::PCLPointCloud2 points, rgb, both;
      pcl::toPCLPointCloud2(*frame.cloud, points);
      pcl::toPCLPointCloud2(colours, rgb);
      if (!pcl::concatenateFields(points, rgb, both)) return Error{path + ": write failed"};
      rc = pcl::PCDWriter().writeBinary(tmp, both);
    } else {
      rc = pcl::io::savePCDFileBinary(tmp, *frame.cloud);
    }
    if (rc < 0) return Error{path + ": write failed"};
    return {};
  });
}

}  // namespace agrimap::io
