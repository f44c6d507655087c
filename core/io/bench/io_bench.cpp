// Read throughput of agrimap's readers (ROS 1 bags, MCAP, LAS) against a plain sequential read
// of the same file (the physical limit: every byte through read(2) in 1 MiB blocks), and the
// time to open and list a generated 1 GB ROS 1 bag. Prints a Markdown table for
// docs/benchmarks/io.md (scripts/bench-io.sh). Every figure is the best of `kRepeats` runs, with
// the page cache warm for both sides. Not a test: nothing here asserts a speed.
// Usage: io_bench SHARED_DATA_DIR SCRATCH_DIR
#include <rosbag/bag.h>
#include <sensor_msgs/LaserScan.h>
#include <sensor_msgs/PointCloud2.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <vector>

#include "io/dataset.h"
#include "io/las/las_reader.h"
#include "io/ros2/mcap_writer.h"

namespace fs = std::filesystem;
using agrimap::io::Dataset;

namespace {

constexpr int kRepeats = 3;

double best_seconds(const std::function<void()>& f) {
  double best = 1e30;
  for (int i = 0; i < kRepeats; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    f();
    best = std::min(best,
                    std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  return best;
}

// The baseline: the file's bytes read front to back and summed (so nothing is optimised out).
double sequential_read(const std::string& path) {
  return best_seconds([&] {
    std::ifstream in(path, std::ios::binary);
    std::vector<char> buf(1 << 20);
    unsigned long sum = 0;
    while (in.read(buf.data(), static_cast<std::streamsize>(buf.size())) || in.gcount() > 0) {
      for (std::streamsize i = 0; i < in.gcount(); i += 4096)
        sum += static_cast<unsigned char>(buf[i]);
    }
    if (sum == 1) std::puts("");
  });
}

// Opens the dataset and decodes every message of every readable stream; returns the count.
std::size_t read_all(const std::string& path) {
  auto ds = agrimap::io::open_dataset(path);
  if (!ds.ok()) {
    std::fprintf(stderr, "%s\n", ds.error().c_str());
    std::exit(1);
  }
  agrimap::pipeline::Context ctx;
  std::size_t n = 0;
  for (const auto& s : (*ds)->streams()) {
    if (!s.readable) continue;
    if (s.type == "TF") {  // one read builds the tree from every message of the topic
      if ((*ds)->read(s.name, 0, ctx).ok()) n += s.count;
      continue;
    }
    for (std::size_t i = 0; i < s.count; ++i) n += (*ds)->read(s.name, i, ctx).ok() ? 1 : 0;
  }
  return n;
}

void row(const std::string& what, const std::string& path, double ours, double base,
         std::size_t messages) {
  const double mb = static_cast<double>(fs::file_size(path)) / 1e6;
  std::printf("| %s | %.1f | %zu | %.1f | %.0f | %.0f | %.3f |\n", what.c_str(), mb, messages,
              mb / ours, static_cast<double>(messages) / ours, mb / base, base / ours);
}

void bench_dataset(const std::string& what, const std::string& path) {
  const double base = sequential_read(path);
  std::size_t n = 0;
  const double ours = best_seconds([&] { n = read_all(path); });
  row(what, path, ours, base, n);
}

void bench_las(const std::string& what, const std::string& path) {
  const double base = sequential_read(path);
  std::size_t n = 0;
  const double ours = best_seconds([&] {
    auto d = agrimap::io::read_las(path);
    n = d.ok() ? d->frame.cloud->size() : 0;
  });
  row(what + " (points)", path, ours, base, n);
}

sensor_msgs::PointCloud2 cloud_message(int i, std::size_t points) {
  sensor_msgs::PointCloud2 m;
  m.header.stamp = ros::Time(1000 + i * 0.1);
  m.header.frame_id = "velodyne";
  m.height = 1;
  m.width = static_cast<std::uint32_t>(points);
  for (const char* name : {"x", "y", "z", "intensity"}) {
    sensor_msgs::PointField f;
    f.name = name;
    f.offset = static_cast<std::uint32_t>(4 * m.fields.size());
    f.datatype = sensor_msgs::PointField::FLOAT32;
    f.count = 1;
    m.fields.push_back(f);
  }
  m.point_step = 16;
  m.row_step = static_cast<std::uint32_t>(16 * points);
  m.data.resize(16 * points);
  for (std::size_t k = 0; k < m.data.size(); ++k) m.data[k] = static_cast<std::uint8_t>(k * 31 + i);
  return m;
}

// A ROS 1 bag of `gigabytes` of 1 MiB clouds at 10 Hz plus 10 scans per cloud.
std::size_t write_big_bag(const std::string& path, double gigabytes) {
  rosbag::Bag bag(path, rosbag::bagmode::Write);
  const int clouds = static_cast<int>(gigabytes * 1e9 / (1 << 20));
  std::size_t n = 0;
  for (int i = 0; i < clouds; ++i) {
    bag.write("/points", ros::Time(1000 + i * 0.1), cloud_message(i, (1 << 20) / 16));
    ++n;
    for (int k = 0; k < 10; ++k) {
      sensor_msgs::LaserScan s;
      s.header.stamp = ros::Time(1000 + i * 0.1 + k * 0.01);
      s.header.frame_id = "laser";
      s.ranges.assign(360, 5.0f);
      bag.write("/scan", s.header.stamp, s);
      ++n;
    }
  }
  bag.close();
  return n;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: io_bench SHARED_DATA_DIR SCRATCH_DIR\n");
    return 2;
  }
  const std::string data = argv[1], scratch = argv[2];
  fs::create_directories(scratch);
  std::printf(
      "| file | MB | messages | ours MB/s | ours msgs/s | sequential read MB/s | "
      "ours / sequential |\n|---|---|---|---|---|---|---|\n");
  bench_dataset("ROS 1 bag, uncompressed: ccny_laser_scan_matcher_demo.bag",
                data + "/bags/ccny_laser_scan_matcher_demo.bag");
  bench_dataset("ROS 1 bag, bz2 chunks: robot_localization_test1.bag",
                data + "/bags/robot_localization_test1.bag");
  bench_dataset("ROS 1 bag, lz4 chunks: embag_test.bag", data + "/bags/embag_test.bag");
  bench_dataset("MCAP (shared): ccny_scan.mcap", data + "/ros2/ccny_scan.mcap");
  // A larger MCAP of clouds, zstd chunks, written by our writer.
  {
    agrimap::io::Ros1BagContent c;
    for (int i = 0; i < 100; ++i) {
      auto cloud = std::make_shared<agrimap::Cloud>();
      for (int k = 0; k < 60000; ++k) {
        agrimap::PointXYZIRT p;
        p.x = 0.001f * static_cast<float>(k);
        p.y = static_cast<float>(i);
        p.z = static_cast<float>(k % 100);
        p.intensity = static_cast<float>(k % 255);
        p.ring = static_cast<std::uint16_t>(k % 32);
        p.time = 1e-6f * static_cast<float>(k);
        cloud->push_back(p);
      }
      agrimap::PointCloudFrame f;
      f.stamp = 1000 + 0.1 * i;
      f.frame_id = "velodyne";
      f.cloud = cloud;
      c.clouds["/points"].push_back(f);
    }
    const std::string path = scratch + "/clouds_zstd.mcap";
    if (!agrimap::io::write_mcap(path, c).ok()) return 1;
    bench_dataset("MCAP, zstd chunks (generated, 100 clouds of 60k points)", path);
    fs::remove(path);
  }
  for (const char* f : {"sample_c.las", "mvk-thin.las", "autzen-thin.las", "Haystack_Rock.las"}) {
    bench_las(std::string("LAS: ") + f, data + "/aerial/" + f);
  }

  const std::string big = scratch + "/big.bag";
  const auto t0 = std::chrono::steady_clock::now();
  const std::size_t written = write_big_bag(big, 1.0);
  const double write_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::size_t listed = 0;
  const double open_s = best_seconds([&] {
    auto ds = agrimap::io::open_dataset(big);
    listed = 0;
    if (ds.ok()) {
      for (const auto& s : (*ds)->streams()) listed += s.count;
    }
  });
  const double base = sequential_read(big);
  const double gb = static_cast<double>(fs::file_size(big)) / 1e9;
  std::printf("\n| generated ROS 1 bag | value |\n|---|---|\n");
  std::printf(
      "| size | %.3f GB, %zu messages (1 MiB clouds + 360-beam scans), written in %.1f s |\n", gb,
      written, write_s);
  std::printf(
      "| open + list every topic (count, first/last stamp) | %.3f s, %zu messages listed |\n",
      open_s, listed);
  std::printf("| plain sequential read of the file | %.3f s (%.0f MB/s) |\n", base,
              gb * 1e3 / base);
  std::printf("| open + list / sequential read | %.4f |\n", open_s / base);
  fs::remove(big);
  return listed == written ? 0 : 1;
}
