#include "io/ros2/cdr_reader.h"

#include <cstring>

namespace agrimap::io {

CdrReader::CdrReader(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {
  if (!data || size < 4) {
    fail("shorter than the 4-byte CDR header");
  } else if (data[0] != 0 || data[1] > 1) {
    fail("unsupported CDR encapsulation " + std::to_string(data[0]) + "/" +
         std::to_string(data[1]) + " (only plain CDR, XCDR1, is read)");
  } else {
    big_endian_ = data[1] == 0;
  }
}

bool CdrReader::fail(const std::string& what) {
  if (ok_) error_ = what;
  ok_ = false;
  return false;
}

bool CdrReader::take(std::size_t size, std::size_t align, const std::uint8_t** p) {
  if (!ok_) return false;
  const std::size_t rel = pos_ - 4;  // alignment counts from the end of the header
  const std::size_t pad = align > 1 ? (align - rel % align) % align : 0;
  if (pad > size_ - pos_ || size > size_ - pos_ - pad) {
    return fail("message truncated at byte " + std::to_string(pos_));
  }
  pos_ += pad;
  *p = data_ + pos_;
  pos_ += size;
  return true;
}

template <class T>
bool CdrReader::read_scalar(T* v) {
  const std::uint8_t* p = nullptr;
  if (!take(sizeof(T), sizeof(T), &p)) return false;
  std::uint8_t b[sizeof(T)];
  std::memcpy(b, p, sizeof(T));
  const bool host_little = [] {
    const std::uint16_t one = 1;
    std::uint8_t first;
    std::memcpy(&first, &one, 1);
    return first == 1;
  }();
  if (big_endian_ == host_little) {
    for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(b[i], b[sizeof(T) - 1 - i]);
  }
  std::memcpy(v, b, sizeof(T));
  return true;
}

bool CdrReader::read(std::uint8_t* v) { return read_scalar(v); }
bool CdrReader::read(std::int8_t* v) { return read_scalar(v); }
bool CdrReader::read(std::uint16_t* v) { return read_scalar(v); }
bool CdrReader::read(std::uint32_t* v) { return read_scalar(v); }
bool CdrReader::read(std::int32_t* v) { return read_scalar(v); }
bool CdrReader::read(std::uint64_t* v) { return read_scalar(v); }
bool CdrReader::read(float* v) { return read_scalar(v); }
bool CdrReader::read(double* v) { return read_scalar(v); }

bool CdrReader::read(bool* v) {
  std::uint8_t b = 0;
  if (!read(&b)) return false;
  *v = b != 0;
  return true;
}

bool CdrReader::read_length(std::uint32_t* n, std::size_t element_size) {
  if (!read(n)) return false;
  if (element_size > 0 && *n > (size_ - pos_) / element_size) {
    return fail("sequence of " + std::to_string(*n) + " elements runs past the message end");
  }
  return true;
}

bool CdrReader::read(std::string* v) {
  std::uint32_t n = 0;
  if (!read_length(&n, 1)) return false;
  const std::uint8_t* p = nullptr;
  if (!take(n, 1, &p)) return false;
  // The length counts a trailing NUL; tolerate writers that leave it out.
  std::size_t len = n;
  while (len > 0 && p[len - 1] == 0) --len;
  v->assign(reinterpret_cast<const char*>(p), len);
  return true;
}

bool CdrReader::read(std::vector<float>* v) {
  std::uint32_t n = 0;
  if (!read_length(&n, sizeof(float))) return false;
  v->resize(n);
  for (auto& x : *v) {
    if (!read(&x)) return false;
  }
  return true;
}

bool CdrReader::read_doubles(double* out, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) {
    if (!read(&out[i])) return false;
  }
  return true;
}

bool CdrReader::read(std::vector<std::uint8_t>* v) {
  std::uint32_t n = 0;
  if (!read_length(&n, 1)) return false;
  const std::uint8_t* p = nullptr;
  if (!take(n, 1, &p)) return false;
  v->assign(p, p + n);
  return true;
}

}  // namespace agrimap::io
