#include "io/ros2/mcap_records.h"

#include <lz4frame.h>
#include <zlib.h>
#include <zstd.h>

#include <cstring>
#include <new>

namespace agrimap::io::mcap {

bool Cursor::need(std::size_t n) {
  if (!ok_ || n > left()) {
    ok_ = false;
    p_ = end_;
    return false;
  }
  return true;
}

std::uint8_t Cursor::u8() {
  if (!need(1)) return 0;
  return static_cast<std::uint8_t>(*p_++);
}

std::uint16_t Cursor::u16() {
  const std::uint16_t lo = u8();
  return static_cast<std::uint16_t>(lo | (u8() << 8));
}

std::uint32_t Cursor::u32() {
  const std::uint32_t lo = u16();
  return lo | (static_cast<std::uint32_t>(u16()) << 16);
}

std::uint64_t Cursor::u64() {
  const std::uint64_t lo = u32();
  return lo | (static_cast<std::uint64_t>(u32()) << 32);
}

void Cursor::skip(std::size_t n) {
  if (need(n)) p_ += n;
}

std::string Cursor::str() {
  const std::uint32_t n = u32();
  if (!need(n)) return {};
  std::string s(p_, n);
  p_ += n;
  return s;
}

Cursor Cursor::bytes(bool wide) {
  const std::uint64_t n = wide ? u64() : u32();
  if (n > left() || !need(static_cast<std::size_t>(n))) {
    Cursor bad(end_, 0);
    bad.ok_ = false;
    return bad;
  }
  Cursor c(p_, static_cast<std::size_t>(n));
  p_ += n;
  return c;
}

void Builder::u16(std::uint16_t v) { u8(v & 0xFF), u8(static_cast<std::uint8_t>(v >> 8)); }
void Builder::u32(std::uint32_t v) { u16(v & 0xFFFF), u16(static_cast<std::uint16_t>(v >> 16)); }
void Builder::u64(std::uint64_t v) {
  u32(v & 0xFFFFFFFFu), u32(static_cast<std::uint32_t>(v >> 32));
}
void Builder::str(const std::string& v) { u32(static_cast<std::uint32_t>(v.size())), s_ += v; }
void Builder::bytes(const std::string& v) { str(v); }
void Builder::record(std::uint8_t op, const Builder& content) {
  u8(op);
  u64(content.size());
  s_ += content.s_;
}

std::uint32_t crc32(const char* data, std::size_t size, std::uint32_t crc) {
  return static_cast<std::uint32_t>(::crc32_z(crc, reinterpret_cast<const Bytef*>(data), size));
}

Expected<std::string> compress(const std::string& compression, const std::string& in) {
  if (compression.empty()) return in;
  std::string out;
  if (compression == "zstd") {
    out.resize(ZSTD_compressBound(in.size()));
    const std::size_t n = ZSTD_compress(out.data(), out.size(), in.data(), in.size(), 3);
    if (ZSTD_isError(n)) return Error{std::string("zstd: ") + ZSTD_getErrorName(n)};
    out.resize(n);
  } else if (compression == "lz4") {
    out.resize(LZ4F_compressFrameBound(in.size(), nullptr));
    const std::size_t n = LZ4F_compressFrame(out.data(), out.size(), in.data(), in.size(), nullptr);
    if (LZ4F_isError(n)) return Error{std::string("lz4: ") + LZ4F_getErrorName(n)};
    out.resize(n);
  } else {
    return Error{"unsupported chunk compression '" + compression + "' (zstd, lz4 or none)"};
  }
  return out;
}

Expected<std::string> decompress(const std::string& compression, const char* data, std::size_t size,
                                 std::uint64_t uncompressed_size, std::uint32_t crc) {
  // Chunks are written in memory by recorders; a larger size is a corrupt field.
  constexpr std::uint64_t kMaxChunk = std::uint64_t{1} << 32;
  if (uncompressed_size > kMaxChunk) {
    return Error{"chunk claims " + std::to_string(uncompressed_size) + " bytes uncompressed"};
  }
  std::string out;
  try {
    out.resize(static_cast<std::size_t>(uncompressed_size));
  } catch (const std::bad_alloc&) {
    return Error{"chunk too large to decompress in memory"};
  }
  if (compression.empty()) {
    if (size != uncompressed_size) return Error{"uncompressed chunk size mismatch"};
    if (size) std::memcpy(out.data(), data, size);
  } else if (compression == "zstd") {
    const std::size_t n = ZSTD_decompress(out.data(), out.size(), data, size);
    if (ZSTD_isError(n)) return Error{std::string("zstd: ") + ZSTD_getErrorName(n)};
    if (n != out.size()) return Error{"zstd chunk decompressed to the wrong size"};
  } else if (compression == "lz4") {
    LZ4F_dctx* ctx = nullptr;
    if (LZ4F_isError(LZ4F_createDecompressionContext(&ctx, LZ4F_VERSION))) {
      return Error{"lz4: cannot create a decompression context"};
    }
    std::size_t in_pos = 0, out_pos = 0, rc = 1;
    while (rc != 0 && in_pos < size) {
      std::size_t in_n = size - in_pos, out_n = out.size() - out_pos;
      rc = LZ4F_decompress(ctx, out.data() + out_pos, &out_n, data + in_pos, &in_n, nullptr);
      if (LZ4F_isError(rc)) break;
      in_pos += in_n;
      out_pos += out_n;
      if (in_n == 0 && out_n == 0) break;  // no progress: output full or input exhausted
    }
    LZ4F_freeDecompressionContext(ctx);
    if (LZ4F_isError(rc)) return Error{std::string("lz4: ") + LZ4F_getErrorName(rc)};
    if (rc != 0 || out_pos != out.size()) return Error{"lz4 chunk is truncated or mis-sized"};
  } else {
    return Error{"unsupported chunk compression '" + compression + "'"};
  }
  if (crc != 0) {
    const auto got =
        ::crc32_z(::crc32(0L, Z_NULL, 0), reinterpret_cast<const Bytef*>(out.data()), out.size());
    if (static_cast<std::uint32_t>(got) != crc) return Error{"chunk CRC mismatch"};
  }
  return out;
}

}  // namespace agrimap::io::mcap
