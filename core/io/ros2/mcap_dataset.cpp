// MCAP files as Ros2Datasets. Opening uses the summary section (schemas, channels, chunk
// indexes) and each chunk's message index records when the footer points at them, so no
// message data is read; otherwise (no summary, no message indexes, or a summary that does
// not parse) it scans the data section record by record, decompressing chunks. fetch() reads
// one message record, decompressing its chunk (the last chunk is cached).
#include <filesystem>
#include <fstream>
#include <map>

#include "io/file_key.h"
#include "io/ros2/mcap_records.h"
#include "io/ros2/ros2_dataset.h"

namespace agrimap::io {
namespace {

using namespace mcap;  // NOLINT: the record opcodes

constexpr std::uint64_t kDirect = ~std::uint64_t{0};  // Entry::a of a message outside chunks

class McapFile : public Ros2Dataset {
 public:
  explicit McapFile(std::string path) : Ros2Dataset(std::move(path)) {}
  std::string format() const override { return "mcap"; }
  Status open(std::uint64_t key);

 protected:
  Expected<std::string> fetch(const Topic& t, const Entry& e) override;

 private:
  struct Chunk {
    std::uint64_t offset = 0;  // of the chunk record's opcode in the file
    std::uint64_t length = 0;  // whole record, opcode and length included
  };
  struct Channel {
    std::string topic, encoding;
    std::uint16_t schema = 0;
  };
  Expected<std::string> read_at(std::uint64_t offset, std::uint64_t size);
  // Decompresses chunk `chunk` into cached_ (kept until another chunk is loaded).
  Status load_chunk(std::size_t chunk);
  // Schema / channel / message records, from the data section or the summary.
  Status on_record(std::uint8_t op, Cursor c, std::uint64_t a, std::uint64_t b);
  Status scan_records(const std::string& data, std::uint64_t a);
  Status linear_scan();
  // true when the summary indexed every message; false to fall back to the scan.
  bool from_summary();
  std::size_t channel_topic(std::uint16_t channel);

  std::ifstream in_;
  std::uint64_t size_ = 0;
  std::map<std::uint16_t, std::string> schemas_;  // id -> name (the ROS 2 type)
  std::map<std::uint16_t, Channel> channels_;
  std::map<std::uint16_t, std::size_t> channel_topics_;
  std::vector<Chunk> chunks_;
  std::size_t cached_chunk_ = static_cast<std::size_t>(-1);
  std::string cached_;
};

Expected<std::string> McapFile::read_at(std::uint64_t offset, std::uint64_t size) {
  if (offset > size_ || size > size_ - offset) {
    return Error{"record at byte " + std::to_string(offset) + " runs past the end of the file"};
  }
  std::string s(static_cast<std::size_t>(size), '\0');
  in_.clear();
  in_.seekg(static_cast<std::streamoff>(offset));
  if (!in_.read(s.data(), static_cast<std::streamsize>(size))) {
    return Error{"read error at byte " + std::to_string(offset)};
  }
  return s;
}

std::size_t McapFile::channel_topic(std::uint16_t id) {
  auto it = channel_topics_.find(id);
  if (it != channel_topics_.end()) return it->second;
  const Channel& ch = channels_.at(id);
  auto s = schemas_.find(ch.schema);
  const std::size_t t = topic(ch.topic, s == schemas_.end() ? "" : s->second, ch.encoding);
  channel_topics_[id] = t;
  return t;
}

Status McapFile::on_record(std::uint8_t op, Cursor c, std::uint64_t a, std::uint64_t b) {
  if (op == kSchema) {
    const std::uint16_t id = c.u16();
    std::string name = c.str();
    if (c.ok()) schemas_[id] = std::move(name);
  } else if (op == kChannel) {
    const std::uint16_t id = c.u16();
    Channel ch;
    ch.schema = c.u16();
    ch.topic = c.str();
    ch.encoding = c.str();
    if (c.ok()) channels_[id] = std::move(ch);
  } else if (op == kMessage) {
    const std::uint16_t id = c.u16();
    c.u32();  // sequence
    const std::uint64_t log_time = c.u64();
    if (!c.ok()) return Error{"truncated message record"};
    if (!channels_.count(id)) return Error{"message on undeclared channel " + std::to_string(id)};
    topics_[channel_topic(id)].entries.push_back({log_time, a, b});
  }
  return c.ok() ? Status{} : Status{Error{"corrupt record (opcode " + std::to_string(op) + ")"}};
}

// Walks the records of a decompressed chunk; `a` is the chunk number.
Status McapFile::scan_records(const std::string& data, std::uint64_t a) {
  std::size_t pos = 0;
  while (pos < data.size()) {
    Cursor c(data.data() + pos, data.size() - pos);
    const std::uint8_t op = c.u8();
    const std::uint64_t len = c.u64();
    if (!c.ok() || len > c.left()) return Error{"truncated record at byte " + std::to_string(pos)};
    if (auto s = on_record(op, Cursor(c.here(), static_cast<std::size_t>(len)), a, pos); !s.ok()) {
      return s;
    }
    pos += 9 + static_cast<std::size_t>(len);
  }
  return {};
}

// Record by record through the data section, reading only record heads and message
// headers from the file (chunks are read and decompressed whole).
Status McapFile::linear_scan() {
  const std::uint64_t end = size_ - kMagicSize;  // the closing magic
  for (std::uint64_t pos = kMagicSize; pos < end;) {
    const std::string at = " at byte " + std::to_string(pos);
    if (end - pos < 9) return Error{"truncated record" + at};
    auto head = read_at(pos, 9);
    if (!head.ok()) return Error{head.error()};
    Cursor h(head->data(), head->size());
    const std::uint8_t op = h.u8();
    const std::uint64_t len = h.u64();
    if (len > end - pos - 9) return Error{"truncated record" + at};
    if (op == kDataEnd || op == kFooter) return {};
    if (op == kChunk) {
      chunks_.push_back({pos, 9 + len});
      if (auto s = load_chunk(chunks_.size() - 1); !s.ok()) return Error{s.error() + at};
      if (auto s = scan_records(cached_, chunks_.size() - 1); !s.ok()) {
        return Error{s.error() + " in the chunk" + at};
      }
    } else if (op == kSchema || op == kChannel || op == kMessage) {
      // A message's channel, sequence and log time are its first 14 bytes.
      auto body = read_at(pos + 9, op == kMessage ? std::min<std::uint64_t>(len, 22) : len);
      if (!body.ok()) return Error{body.error()};
      if (auto s = on_record(op, Cursor(body->data(), body->size()), kDirect, pos); !s.ok()) {
        return Error{s.error() + at};
      }
    }
    pos += 9 + len;
  }
  return Error{"truncated: the data section ends without a DataEnd record"};
}

Status McapFile::load_chunk(std::size_t chunk) {
  if (chunk == cached_chunk_) return {};
  if (chunk >= chunks_.size()) return Error{"bad chunk number"};
  auto rec = read_at(chunks_[chunk].offset, chunks_[chunk].length);
  if (!rec.ok()) return Error{rec.error()};
  Cursor c(rec->data(), rec->size());
  if (c.u8() != kChunk) return Error{"no chunk record where the index points"};
  c.u64();  // record length
  c.u64();  // message start time
  c.u64();  // message end time
  const std::uint64_t usize = c.u64();
  const std::uint32_t crc = c.u32();
  const std::string compression = c.str();
  Cursor records = c.bytes(true);
  if (!c.ok() || !records.ok()) return Error{"corrupt chunk header"};
  auto out = decompress(compression, records.here(), records.left(), usize, crc);
  if (!out.ok()) return Error{"chunk: " + out.error()};
  cached_chunk_ = chunk;
  cached_ = std::move(*out);
  return {};
}

bool McapFile::from_summary() {
  if (size_ < 2 * kMagicSize + 29) return false;
  auto tail = read_at(size_ - kMagicSize - 29, 29);
  if (!tail.ok()) return false;
  Cursor f(tail->data(), tail->size());
  if (f.u8() != kFooter || f.u64() != 20) return false;
  const std::uint64_t summary_start = f.u64(), offsets_start = f.u64();
  const std::uint64_t summary_end = offsets_start ? offsets_start : size_ - kMagicSize - 29;
  if (summary_start < kMagicSize || summary_start >= summary_end || summary_end > size_) {
    return false;
  }
  auto summary = read_at(summary_start, summary_end - summary_start);
  if (!summary.ok()) return false;
  std::vector<std::pair<std::uint64_t, std::uint64_t>> indexes;  // offset, length per chunk
  std::size_t pos = 0;
  while (pos < summary->size()) {
    Cursor c(summary->data() + pos, summary->size() - pos);
    const std::uint8_t op = c.u8();
    const std::uint64_t len = c.u64();
    if (!c.ok() || len > c.left()) return false;
    Cursor r(c.here(), static_cast<std::size_t>(len));
    if (op == kChunkIndex) {
      r.u64();
      r.u64();
      const std::uint64_t chunk_offset = r.u64(), chunk_length = r.u64();
      r.bytes();  // message_index_offsets: the records follow the chunk, read them in one go
      const std::uint64_t index_length = r.u64();
      if (!r.ok() || index_length == 0) return false;  // no message indexes: scan instead
      chunks_.push_back({chunk_offset, chunk_length});
      indexes.emplace_back(chunk_offset + chunk_length, index_length);
    } else if (op == kSchema || op == kChannel) {
      if (!on_record(op, r, 0, 0).ok()) return false;
    }
    pos += 9 + static_cast<std::size_t>(len);
  }
  if (chunks_.empty()) return false;  // messages outside chunks: only a scan finds them
  for (std::size_t k = 0; k < indexes.size(); ++k) {
    auto data = read_at(indexes[k].first, indexes[k].second);
    if (!data.ok()) return false;
    for (std::size_t p = 0; p < data->size();) {
      Cursor c(data->data() + p, data->size() - p);
      const std::uint8_t op = c.u8();
      const std::uint64_t len = c.u64();
      if (!c.ok() || len > c.left()) return false;
      Cursor r(c.here(), static_cast<std::size_t>(len));
      if (op == kMessageIndex) {
        const std::uint16_t id = r.u16();
        Cursor recs = r.bytes();
        if (!r.ok() || !channels_.count(id)) return false;
        const std::size_t t = channel_topic(id);
        while (recs.left() >= 16) {
          const std::uint64_t log_time = recs.u64(), offset = recs.u64();
          topics_[t].entries.push_back({log_time, k, offset});
        }
      }
      p += 9 + static_cast<std::size_t>(len);
    }
  }
  return true;
}

Status McapFile::open(std::uint64_t key) {
  content_key_ = key;
  in_.open(path(), std::ios::binary);
  if (!in_) return Error{"cannot open"};
  in_.seekg(0, std::ios::end);
  size_ = static_cast<std::uint64_t>(in_.tellg());
  auto head = read_at(0, std::min<std::uint64_t>(size_, kMagicSize));
  if (!head.ok() || *head != std::string(kMagic, kMagicSize)) return Error{"no MCAP magic"};
  auto tail = read_at(size_ - std::min<std::uint64_t>(size_, kMagicSize), kMagicSize);
  if (size_ < 2 * kMagicSize || !tail.ok() || *tail != std::string(kMagic, kMagicSize)) {
    return Error{
        "truncated: it does not end with the MCAP magic (an interrupted recording? "
        "`mcap recover` can repair it)"};
  }
  if (from_summary()) {
    for (const auto& [id, ch] : channels_) channel_topic(id);  // list silent channels too
    finish_index();
    return {};
  }
  topics_.clear();
  schemas_.clear();
  channels_.clear();
  channel_topics_.clear();
  chunks_.clear();
  cached_chunk_ = static_cast<std::size_t>(-1);
  if (auto s = linear_scan(); !s.ok()) return s;
  for (const auto& [id, ch] : channels_) channel_topic(id);
  finish_index();
  return {};
}

Expected<std::string> McapFile::fetch(const Topic& t, const Entry& e) {
  const std::string where = path() + ": message on '" + t.info.name + "'";
  std::string direct;
  const std::string* rec = &direct;
  std::size_t pos = 0;
  if (e.a == kDirect) {
    auto head = read_at(e.b, 9);
    if (!head.ok()) return Error{where + ": " + head.error()};
    Cursor h(head->data(), head->size());
    h.u8();
    auto body = read_at(e.b, 9 + h.u64());
    if (!body.ok()) return Error{where + ": " + body.error()};
    direct = std::move(*body);
  } else {
    if (auto s = load_chunk(static_cast<std::size_t>(e.a)); !s.ok()) {
      return Error{where + ": " + s.error()};
    }
    rec = &cached_;
    if (e.b > cached_.size()) return Error{where + ": index points outside its chunk"};
    pos = static_cast<std::size_t>(e.b);
  }
  Cursor c(rec->data() + pos, rec->size() - pos);
  const std::uint8_t op = c.u8();
  const std::uint64_t len = c.u64();
  if (!c.ok() || op != kMessage || len > c.left() || len < 22) {
    return Error{where + ": no message record where the index points"};
  }
  return std::string(c.here() + 22, static_cast<std::size_t>(len) - 22);
}

}  // namespace

Expected<std::shared_ptr<Dataset>> open_mcap(const std::string& path) {
  auto key = quick_file_key(path);
  if (!key.ok()) return Error{key.error()};
  auto ds = std::make_shared<McapFile>(path);
  if (auto s = ds->open(*key); !s.ok())
    return Error{path + ": not a readable MCAP file (" + s.error() + ")"};
  return std::shared_ptr<Dataset>(ds);
}

}  // namespace agrimap::io
