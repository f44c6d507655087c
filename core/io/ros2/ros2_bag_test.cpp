#include <gtest/gtest.h>
#include <lz4frame.h>
#include <zlib.h>
#include <zstd.h>

#include <cmath>
#include <cstring>
#include <filesystem>

#include "io/io_test_util.h"
#include "io/ros2/ros2_dataset.h"
#include "model/laser_scan.h"

namespace agrimap::io {
namespace {

namespace fs = std::filesystem;
using test::shared_data;

// The 360 scans of the ROS 1 CCNY bag, read by our ROS 1 reader: the reference.
const std::vector<LaserScan>& ros1_scans() {
  static const std::vector<LaserScan> scans = [] {
    std::vector<LaserScan> out;
    auto ds = open_dataset(shared_data("bags/ccny_laser_scan_matcher_demo.bag"));
    if (!ds.ok()) return out;
    pipeline::Context ctx;
    for (std::size_t i = 0; i < 360; ++i) {
      auto p = (*ds)->read("/scan", i, ctx);
      if (p.ok() && p->get<LaserScan>()) out.push_back(*p->get<LaserScan>());
    }
    return out;
  }();
  return scans;
}

// Every scan of `ds` matches the ROS 1 bag's bit for bit, frame without the leading '/'.
void expect_ccny_scans(Dataset& ds) {
  const auto& ref = ros1_scans();
  ASSERT_EQ(ref.size(), 360u);
  const auto streams = ds.streams();
  ASSERT_EQ(streams.size(), 1u);
  EXPECT_EQ(streams[0].name, "/scan");
  EXPECT_EQ(streams[0].type, "LaserScan");
  EXPECT_TRUE(streams[0].readable);
  ASSERT_EQ(streams[0].count, 360u);
  EXPECT_NEAR(streams[0].last_stamp - streams[0].first_stamp, 35.8, 0.05);
  pipeline::Context ctx;
  for (std::size_t i = 0; i < 360; ++i) {
    auto p = ds.read("/scan", i, ctx);
    ASSERT_TRUE(p.ok()) << p.error();
    const auto* s = p->get<LaserScan>();
    ASSERT_NE(s, nullptr);
    ASSERT_EQ(s->ranges.size(), ref[i].ranges.size()) << i;
    EXPECT_EQ(std::memcmp(s->ranges.data(), ref[i].ranges.data(), s->ranges.size() * 4), 0) << i;
    EXPECT_EQ(s->frame_id, "laser");
    EXPECT_EQ("/" + s->frame_id, ref[i].frame_id);
    EXPECT_DOUBLE_EQ(s->stamp, ref[i].stamp);
    EXPECT_EQ(s->angle_min, ref[i].angle_min);
    EXPECT_EQ(s->angle_increment, ref[i].angle_increment);
    EXPECT_EQ(s->range_max, ref[i].range_max);
  }
  EXPECT_FALSE(ds.read("/scan", 360, ctx).ok());
  EXPECT_FALSE(ds.read("/none", 0, ctx).ok());
}

TEST(Ros2Bag, SqliteFolderMetadataAndDb3GiveTheRos1Scans) {
  AGRIMAP_REQUIRE_SHARED_DATA();
  const std::string dir = shared_data("ros2/ccny_scan_db3");
  for (const std::string& p : {dir, dir + "/metadata.yaml", dir + "/ccny_scan_db3_0.db3"}) {
    auto ds = open_dataset(p);
    ASSERT_TRUE(ds.ok()) << ds.error();
    EXPECT_EQ((*ds)->format(), "rosbag2-sqlite3");
    expect_ccny_scans(**ds);
  }
}

TEST(Ros2Bag, McapGivesTheRos1Scans) {
  AGRIMAP_REQUIRE_SHARED_DATA();
  auto ds = open_dataset(shared_data("ros2/ccny_scan.mcap"));
  ASSERT_TRUE(ds.ok()) << ds.error();
  EXPECT_EQ((*ds)->format(), "mcap");
  expect_ccny_scans(**ds);
  auto* r2 = dynamic_cast<Ros2Dataset*>(ds->get());
  ASSERT_NE(r2, nullptr);
  EXPECT_EQ(r2->ros_type("/scan"), "sensor_msgs/msg/LaserScan");
}

// --- a small MCAP writer for chunked variants -------------------------------------------

struct Buf {
  std::string s;
  void u8(std::uint8_t v) { s.push_back(static_cast<char>(v)); }
  void u16(std::uint16_t v) { u8(v & 0xff), u8(v >> 8); }
  void u32(std::uint32_t v) { u16(v & 0xffff), u16(static_cast<std::uint16_t>(v >> 16)); }
  void u64(std::uint64_t v) { u32(v & 0xffffffffu), u32(static_cast<std::uint32_t>(v >> 32)); }
  void str(const std::string& v) { u32(static_cast<std::uint32_t>(v.size())), s += v; }
  void record(std::uint8_t op, const Buf& body) { u8(op), u64(body.s.size()), s += body.s; }
};

std::string compress(const std::string& how, const std::string& in) {
  if (how == "zstd") {
    std::string out(ZSTD_compressBound(in.size()), '\0');
    out.resize(ZSTD_compress(out.data(), out.size(), in.data(), in.size(), 3));
    return out;
  }
  if (how == "lz4") {
    std::string out(LZ4F_compressFrameBound(in.size(), nullptr), '\0');
    out.resize(LZ4F_compressFrame(out.data(), out.size(), in.data(), in.size(), nullptr));
    return out;
  }
  return in;
}

struct Msg {
  std::uint64_t log_time;
  std::string data;
};

// Schema, channel, chunks of `per_chunk` messages each with their message index, DataEnd,
// then (when `summary`) schema, channel and chunk indexes, and the footer.
std::string make_mcap(const std::vector<Msg>& msgs, const std::string& compression, bool summary,
                      std::size_t per_chunk, bool garble_chunks = false) {
  Buf f;
  f.s.assign("\x89MCAP0\r\n", 8);
  Buf header, schema, channel;
  header.str("ros2"), header.str("agrimap-test");
  f.record(0x01, header);
  schema.u16(1), schema.str("sensor_msgs/msg/LaserScan"), schema.str("ros2msg"), schema.str("");
  channel.u16(1), channel.u16(1), channel.str("/scan"), channel.str("cdr"), channel.u32(0);
  f.record(0x03, schema);
  f.record(0x04, channel);
  Buf indexes;
  for (std::size_t first = 0; first < msgs.size(); first += per_chunk) {
    Buf records, index_entries;
    const std::size_t last = std::min(msgs.size(), first + per_chunk);
    for (std::size_t i = first; i < last; ++i) {
      index_entries.u64(msgs[i].log_time), index_entries.u64(records.s.size());
      Buf m;
      m.u16(1), m.u32(static_cast<std::uint32_t>(i)), m.u64(msgs[i].log_time);
      m.u64(msgs[i].log_time), m.s += msgs[i].data;
      records.record(0x05, m);
    }
    std::string packed = compress(compression, records.s);
    if (garble_chunks) packed.assign(packed.size(), 'x');
    Buf chunk;
    chunk.u64(msgs[first].log_time), chunk.u64(msgs[last - 1].log_time);
    chunk.u64(records.s.size());
    chunk.u32(static_cast<std::uint32_t>(
        crc32(0, reinterpret_cast<const Bytef*>(records.s.data()), records.s.size())));
    chunk.str(compression), chunk.u64(packed.size()), chunk.s += packed;
    const std::uint64_t chunk_offset = f.s.size();
    f.record(0x06, chunk);
    const std::uint64_t chunk_length = f.s.size() - chunk_offset, index_offset = f.s.size();
    Buf mi;
    mi.u16(1), mi.str(index_entries.s);
    f.record(0x07, mi);
    Buf ci;
    ci.u64(msgs[first].log_time), ci.u64(msgs[last - 1].log_time), ci.u64(chunk_offset);
    ci.u64(chunk_length), ci.u32(10), ci.u16(1), ci.u64(index_offset);
    ci.u64(f.s.size() - index_offset), ci.str(compression), ci.u64(packed.size());
    ci.u64(records.s.size());
    indexes.record(0x08, ci);
  }
  Buf data_end;
  data_end.u32(0);
  f.record(0x0F, data_end);
  const std::uint64_t summary_start = summary ? f.s.size() : 0;
  if (summary) {
    f.record(0x03, schema);
    f.record(0x04, channel);
    f.s += indexes.s;
  }
  Buf footer;
  footer.u64(summary_start), footer.u64(0), footer.u32(0);
  f.record(0x02, footer);
  f.s.append("\x89MCAP0\r\n", 8);
  return f.s;
}

std::vector<Msg> ccny_messages() {
  std::vector<Msg> msgs;
  auto ds = open_mcap(shared_data("ros2/ccny_scan.mcap"));
  if (!ds.ok()) return msgs;
  auto* r2 = dynamic_cast<Ros2Dataset*>(ds->get());
  for (std::size_t i = 0; i < 360; ++i) {
    auto raw = r2->raw("/scan", i);
    if (!raw.ok()) return {};
    msgs.push_back({static_cast<std::uint64_t>(std::llround(r2->stamp("/scan", i) * 1e9)), *raw});
  }
  return msgs;
}

TEST(Ros2Bag, ChunkedMcapWithAndWithoutSummaryInEveryCompression) {
  AGRIMAP_REQUIRE_SHARED_DATA();
  const auto msgs = ccny_messages();
  ASSERT_EQ(msgs.size(), 360u);
  const std::string dir = test::temp_dir("mcap_chunked");
  for (const std::string comp : {"", "zstd", "lz4"}) {
    for (bool summary : {true, false}) {
      SCOPED_TRACE("compression '" + comp + "', summary " + std::to_string(summary));
      const std::string path =
          test::write_bytes(dir + "/c_" + comp + std::to_string(summary) + ".mcap",
                            make_mcap(msgs, comp, summary, 50));
      auto ds = open_dataset(path);
      ASSERT_TRUE(ds.ok()) << ds.error();
      expect_ccny_scans(**ds);
    }
  }
}

TEST(Ros2Bag, SummaryIndexIsUsedWithoutDecompressingChunks) {
  AGRIMAP_REQUIRE_SHARED_DATA();
  const auto msgs = ccny_messages();
  ASSERT_EQ(msgs.size(), 360u);
  const std::string dir = test::temp_dir("mcap_lazy");
  // Garbage chunk payloads: the indexed file opens (nothing decompressed), reads then fail
  // cleanly; without the summary the linear scan must decompress and fails at open.
  auto lazy =
      open_dataset(test::write_bytes(dir + "/a.mcap", make_mcap(msgs, "zstd", true, 60, true)));
  ASSERT_TRUE(lazy.ok()) << lazy.error();
  EXPECT_EQ((*lazy)->streams().at(0).count, 360u);
  pipeline::Context ctx;
  auto r = (*lazy)->read("/scan", 5, ctx);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().find("zstd"), std::string::npos) << r.error();
  auto scan =
      open_dataset(test::write_bytes(dir + "/b.mcap", make_mcap(msgs, "zstd", false, 60, true)));
  ASSERT_FALSE(scan.ok());
  EXPECT_NE(scan.error().find("b.mcap"), std::string::npos) << scan.error();
}

// Opens and reads everything; any outcome but a crash is fine, errors must name the file.
void open_and_read_all(const std::string& path) {
  auto ds = open_dataset(path);
  if (!ds.ok()) {
    EXPECT_NE(ds.error().find(fs::path(path).filename().string()), std::string::npos) << ds.error();
    return;
  }
  pipeline::Context ctx;
  for (const auto& s : (*ds)->streams()) {
    for (std::size_t i = 0; i < s.count; ++i) (void)(*ds)->read(s.name, i, ctx);
  }
}

TEST(Ros2Bag, TruncatedAndBitFlippedFilesGiveErrorsNotCrashes) {
  AGRIMAP_REQUIRE_SHARED_DATA();
  const std::string dir = test::temp_dir("ros2_bad");
  const auto msgs = ccny_messages();
  ASSERT_EQ(msgs.size(), 360u);
  const std::vector<std::pair<std::string, std::string>> sources = {
      {"plain.mcap", test::read_bytes(shared_data("ros2/ccny_scan.mcap"))},
      {"zstd.mcap", make_mcap(msgs, "zstd", true, 40)},
      {"lz4.mcap", make_mcap(msgs, "lz4", false, 40)},
      {"bag.db3", test::read_bytes(shared_data("ros2/ccny_scan_db3/ccny_scan_db3_0.db3"))}};
  for (const auto& [name, bytes] : sources) {
    SCOPED_TRACE(name);
    for (double frac : {0.0, 0.001, 0.3, 0.5, 0.9, 0.9999}) {
      const std::string path = dir + "/cut_" + name;
      test::write_bytes(path, bytes.substr(0, static_cast<std::size_t>(bytes.size() * frac)));
      if (name != "bag.db3") {
        auto ds = open_dataset(path);
        EXPECT_FALSE(ds.ok());  // a cut MCAP has no footer: a clear error
        if (!ds.ok()) {
          EXPECT_NE(ds.error().find("cut_" + name), std::string::npos) << ds.error();
        }
      } else {
        open_and_read_all(path);
      }
    }
    std::uint32_t seed = 12345;
    for (int trial = 0; trial < 40; ++trial) {
      std::string flipped = bytes;
      for (int k = 0; k < 8; ++k) {
        seed = seed * 1664525u + 1013904223u;
        flipped[seed % flipped.size()] ^= static_cast<char>(1u << (seed >> 29));
      }
      open_and_read_all(test::write_bytes(dir + "/flip_" + name, flipped));
    }
  }
}

TEST(Ros2Bag, NotABagIsAnError) {
  const std::string dir = test::temp_dir("ros2_none");
  EXPECT_FALSE(open_dataset(dir).ok());  // a folder without metadata.yaml
  EXPECT_FALSE(open_dataset(test::write_bytes(dir + "/x.db3", "not sqlite at all")).ok());
  EXPECT_FALSE(open_dataset(test::write_bytes(dir + "/x.mcap", "\x89MCAP0\r\n")).ok());
}

}  // namespace
}  // namespace agrimap::io
