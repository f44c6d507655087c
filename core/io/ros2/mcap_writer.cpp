#include "io/ros2/mcap_writer.h"

#include <algorithm>
#include <fstream>
#include <functional>
#include <map>

#include "io/ros2/mcap_records.h"
#include "io/ros2/ros2_encode.h"
#include "model/atomic_file.h"

namespace agrimap::io {
namespace {

using mcap::Builder;

struct Pending {
  std::string topic;
  ros2::EncodedMessage msg;
};

struct ChunkIndex {
  std::uint64_t start_time = 0, end_time = 0, offset = 0, length = 0;
  std::map<std::uint16_t, std::uint64_t> index_offsets;  // channel -> its MessageIndex record
  std::uint64_t index_length = 0, compressed = 0, uncompressed = 0;
};

// Appends records to the file, keeping the offset and the running CRC of the data section.
class Sink {
 public:
  explicit Sink(std::ofstream& out) : out_(out) {}
  void write(const std::string& bytes) {
    out_.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    crc_ = mcap::crc32(bytes.data(), bytes.size(), crc_);
    offset_ += bytes.size();
  }
  void record(std::uint8_t op, const Builder& content) {
    Builder b;
    b.record(op, content);
    write(b.data());
  }
  std::uint64_t offset() const { return offset_; }
  std::uint32_t crc() const { return crc_; }
  void reset_crc() { crc_ = 0; }

 private:
  std::ofstream& out_;
  std::uint64_t offset_ = 0;
  std::uint32_t crc_ = 0;
};

// The messages of `content`, encoded and ordered by stamp (stable: ties keep topic order).
std::vector<Pending> encode_all(const Ros1BagContent& content) {
  std::vector<Pending> all;
  for (const auto& [topic, v] : content.scans) {
    for (const auto& m : v) all.push_back({topic, ros2::encode(m)});
  }
  for (const auto& [topic, v] : content.clouds) {
    for (const auto& m : v) all.push_back({topic, ros2::encode(m)});
  }
  for (const auto& [topic, v] : content.odometry) {
    for (const auto& m : v) all.push_back({topic, ros2::encode(m)});
  }
  for (const auto& t : content.tf) all.push_back({"/tf", ros2::encode({t})});
  if (!content.tf_static.empty()) all.push_back({"/tf_static", ros2::encode(content.tf_static)});
  std::stable_sort(all.begin(), all.end(), [](const Pending& a, const Pending& b) {
    return a.msg.stamp_ns < b.msg.stamp_ns;
  });
  return all;
}

class Writer {
 public:
  Writer(std::ofstream& out, const McapWriteOptions& options) : sink_(out), options_(options) {}
  Status write(const std::vector<Pending>& messages);

 private:
  Status flush_chunk();
  Builder schema_record(std::uint16_t id, const std::string& type) const;
  Builder channel_record(std::uint16_t id) const;

  Sink sink_;
  McapWriteOptions options_;
  std::map<std::string, std::uint16_t> schema_ids_;  // ROS 2 type -> id
  struct Channel {
    std::string topic;
    std::uint16_t schema = 0;
    std::uint32_t sequence = 0;
    std::uint64_t count = 0;
  };
  std::vector<Channel> channels_;  // id = index + 1
  Builder chunk_;
  std::map<std::uint16_t, Builder> chunk_index_entries_;  // channel -> (log time, offset)*
  std::uint64_t chunk_start_ = 0, chunk_end_ = 0;
  std::vector<ChunkIndex> chunk_indexes_;
};

Builder Writer::schema_record(std::uint16_t id, const std::string& type) const {
  Builder b;
  b.u16(id);
  b.str(type);
  b.str("ros2msg");
  b.bytes(ros2::ros2msg_schema(type));
  return b;
}

Builder Writer::channel_record(std::uint16_t id) const {
  const Channel& c = channels_[id - 1];
  Builder b;
  b.u16(id);
  b.u16(c.schema);
  b.str(c.topic);
  b.str("cdr");
  b.u32(0);  // metadata: an empty map
  return b;
}

Status Writer::flush_chunk() {
  if (chunk_.size() == 0) return Status::Ok();
  auto compressed = mcap::compress(options_.compression, chunk_.data());
  if (!compressed.ok()) return Error{compressed.error()};
  ChunkIndex ci;
  ci.start_time = chunk_start_;
  ci.end_time = chunk_end_;
  ci.offset = sink_.offset();
  ci.compressed = compressed->size();
  ci.uncompressed = chunk_.size();
  Builder c;
  c.u64(chunk_start_);
  c.u64(chunk_end_);
  c.u64(chunk_.size());
  c.u32(mcap::crc32(chunk_.data().data(), chunk_.size()));
  c.str(options_.compression);
  c.u64(compressed->size());
  c.raw(*compressed);
  sink_.record(mcap::kChunk, c);
  ci.length = sink_.offset() - ci.offset;
  const std::uint64_t index_start = sink_.offset();
  for (auto& [channel, entries] : chunk_index_entries_) {
    ci.index_offsets[channel] = sink_.offset();
    Builder m;
    m.u16(channel);
    m.bytes(entries.data());
    sink_.record(mcap::kMessageIndex, m);
  }
  ci.index_length = sink_.offset() - index_start;
  chunk_indexes_.push_back(std::move(ci));
  chunk_.clear();
  chunk_index_entries_.clear();
  return Status::Ok();
}

Status Writer::write(const std::vector<Pending>& messages) {
  sink_.write(std::string(mcap::kMagic, mcap::kMagicSize));
  Builder header;
  header.str("ros2");
  header.str("agrimap");
  sink_.record(mcap::kHeader, header);
  std::map<std::string, std::uint16_t> channel_ids;
  for (const auto& p : messages) {
    auto s = schema_ids_.emplace(p.msg.type, static_cast<std::uint16_t>(schema_ids_.size() + 1));
    if (s.second) sink_.record(mcap::kSchema, schema_record(s.first->second, p.msg.type));
    auto c = channel_ids.emplace(p.topic, static_cast<std::uint16_t>(channels_.size() + 1));
    if (c.second) {
      channels_.push_back({p.topic, s.first->second, 0, 0});
      sink_.record(mcap::kChannel, channel_record(c.first->second));
    } else if (channels_[c.first->second - 1].schema != s.first->second) {
      return Error{"topic '" + p.topic + "' holds two message types"};
    }
  }
  std::uint64_t first = ~std::uint64_t{0}, last = 0;
  for (const auto& p : messages) {
    const std::uint16_t id = channel_ids.at(p.topic);
    Channel& ch = channels_[id - 1];
    const std::uint64_t t = p.msg.stamp_ns;
    if (chunk_.size() == 0) chunk_start_ = chunk_end_ = t;
    chunk_start_ = std::min(chunk_start_, t);
    chunk_end_ = std::max(chunk_end_, t);
    first = std::min(first, t);
    last = std::max(last, t);
    Builder& index = chunk_index_entries_[id];
    index.u64(t);
    index.u64(chunk_.size());
    Builder m;
    m.u16(id);
    m.u32(ch.sequence++);
    m.u64(t);  // log time
    m.u64(t);  // publish time
    m.raw(p.msg.cdr);
    chunk_.record(mcap::kMessage, m);
    ++ch.count;
    if (chunk_.size() >= options_.chunk_size) {
      if (auto st = flush_chunk(); !st.ok()) return st;
    }
  }
  if (auto st = flush_chunk(); !st.ok()) return st;
  Builder data_end;
  data_end.u32(sink_.crc());
  sink_.record(mcap::kDataEnd, data_end);

  // Summary: one group per record kind, then the offsets of the groups, then the footer.
  sink_.reset_crc();
  const std::uint64_t summary_start = sink_.offset();
  std::vector<std::pair<std::uint8_t, std::pair<std::uint64_t, std::uint64_t>>> groups;
  auto group = [&](std::uint8_t op, const std::function<void()>& body) {
    const std::uint64_t at = sink_.offset();
    body();
    if (sink_.offset() > at) groups.push_back({op, {at, sink_.offset() - at}});
  };
  group(mcap::kSchema, [&] {
    for (const auto& [type, id] : schema_ids_) sink_.record(mcap::kSchema, schema_record(id, type));
  });
  group(mcap::kChannel, [&] {
    for (std::size_t i = 0; i < channels_.size(); ++i) {
      sink_.record(mcap::kChannel, channel_record(static_cast<std::uint16_t>(i + 1)));
    }
  });
  group(mcap::kStatistics, [&] {
    Builder s;
    s.u64(messages.size());
    s.u16(static_cast<std::uint16_t>(schema_ids_.size()));
    s.u32(static_cast<std::uint32_t>(channels_.size()));
    s.u32(0);  // attachments
    s.u32(0);  // metadata
    s.u32(static_cast<std::uint32_t>(chunk_indexes_.size()));
    s.u64(messages.empty() ? 0 : first);
    s.u64(last);
    Builder counts;
    for (std::size_t i = 0; i < channels_.size(); ++i) {
      counts.u16(static_cast<std::uint16_t>(i + 1));
      counts.u64(channels_[i].count);
    }
    s.bytes(counts.data());
    sink_.record(mcap::kStatistics, s);
  });
  group(mcap::kChunkIndex, [&] {
    for (const auto& ci : chunk_indexes_) {
      Builder b;
      b.u64(ci.start_time);
      b.u64(ci.end_time);
      b.u64(ci.offset);
      b.u64(ci.length);
      Builder offsets;
      for (const auto& [channel, at] : ci.index_offsets) {
        offsets.u16(channel);
        offsets.u64(at);
      }
      b.bytes(offsets.data());
      b.u64(ci.index_length);
      b.str(options_.compression);
      b.u64(ci.compressed);
      b.u64(ci.uncompressed);
      sink_.record(mcap::kChunkIndex, b);
    }
  });
  const std::uint64_t offsets_start = sink_.offset();
  for (const auto& [op, span] : groups) {
    Builder b;
    b.u8(op);
    b.u64(span.first);
    b.u64(span.second);
    sink_.record(mcap::kSummaryOffset, b);
  }
  // The footer's CRC covers the summary and the footer up to its own CRC field.
  Builder footer_head;
  footer_head.u8(mcap::kFooter);
  footer_head.u64(8 + 8 + 4);
  footer_head.u64(summary_start);
  footer_head.u64(offsets_start);
  sink_.write(footer_head.data());
  Builder tail;
  tail.u32(sink_.crc());
  tail.raw(std::string(mcap::kMagic, mcap::kMagicSize));
  sink_.write(tail.data());
  return Status::Ok();
}

}  // namespace

Status write_mcap(const std::string& path, const Ros1BagContent& content,
                  const McapWriteOptions& options) {
  if (options.compression != "" && options.compression != "zstd" && options.compression != "lz4") {
    return Error{path + ": unsupported MCAP chunk compression '" + options.compression +
                 "' (zstd, lz4 or none)"};
  }
  const auto messages = encode_all(content);
  auto st = write_atomically(path, [&](const std::string& tmp) -> Status {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) return Error{"cannot create " + tmp};
    Writer w(out, options);
    if (auto s = w.write(messages); !s.ok()) return s;
    out.close();
    if (!out) return Error{"write error"};
    return Status::Ok();
  });
  if (!st.ok()) return Error{path + ": " + st.error()};
  return st;
}

}  // namespace agrimap::io
