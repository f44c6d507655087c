// Low-level MCAP parsing (https://mcap.dev/spec): little-endian records of
// `opcode u8, length u64, content`, strings and byte arrays with a u32 length, and chunk
// decompression (zstd through libzstd, lz4 frames through liblz4). Internal to agrimap_io;
// every read is bounds-checked and reports failure instead of throwing.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "model/expected.h"

namespace agrimap::io::mcap {

inline constexpr char kMagic[] = "\x89MCAP0\r\n";  // 8 bytes, at both ends of the file
inline constexpr std::size_t kMagicSize = 8;

enum Op : std::uint8_t {
  kHeader = 0x01,
  kFooter = 0x02,
  kSchema = 0x03,
  kChannel = 0x04,
  kMessage = 0x05,
  kChunk = 0x06,
  kMessageIndex = 0x07,
  kChunkIndex = 0x08,
  kStatistics = 0x0B,
  kSummaryOffset = 0x0E,
  kDataEnd = 0x0F,
};

// Builds one record's content (little-endian), the writer's counterpart of Cursor.
class Builder {
 public:
  void u8(std::uint8_t v) { s_.push_back(static_cast<char>(v)); }
  void u16(std::uint16_t v);
  void u32(std::uint32_t v);
  void u64(std::uint64_t v);
  void str(const std::string& v);    // u32 length + bytes
  void bytes(const std::string& v);  // u32 length + bytes (a byte array or prefixed map)
  void raw(const std::string& v) { s_ += v; }
  // Appends `opcode u8, length u64, content` of `content` to this builder.
  void record(std::uint8_t op, const Builder& content);
  const std::string& data() const { return s_; }
  std::size_t size() const { return s_.size(); }
  void clear() { s_.clear(); }

 private:
  std::string s_;
};

// CRC-32 (zlib's, as MCAP specifies) of `size` bytes, continuing from `crc`.
std::uint32_t crc32(const char* data, std::size_t size, std::uint32_t crc = 0);

// Sequential reader over one record's content.
class Cursor {
 public:
  Cursor(const char* data, std::size_t size) : p_(data), end_(data + size) {}
  bool ok() const { return ok_; }
  std::size_t left() const { return static_cast<std::size_t>(end_ - p_); }
  const char* here() const { return p_; }
  std::uint8_t u8();
  std::uint16_t u16();
  std::uint32_t u32();
  std::uint64_t u64();
  std::string str();  // u32 length + bytes
  // u32 (or u64 when `wide`) length + bytes, returned as a sub-cursor.
  Cursor bytes(bool wide = false);
  void skip(std::size_t n);

 private:
  bool need(std::size_t n);
  const char* p_;
  const char* end_;
  bool ok_ = true;
};

// Decompresses a chunk's records; `compression` is "", "zstd" or "lz4". Checks the size and,
// when `crc` is non-zero, the CRC-32 of the result. Errors say what failed.
// Compresses a chunk's records with "zstd", "lz4" (a frame) or "" (a copy).
Expected<std::string> compress(const std::string& compression, const std::string& records);
Expected<std::string> decompress(const std::string& compression, const char* data, std::size_t size,
                                 std::uint64_t uncompressed_size, std::uint32_t crc);

}  // namespace agrimap::io::mcap
