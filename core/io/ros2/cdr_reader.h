// A bounds-checked reader for OMG CDR (XCDR version 1, "plain" CDR), the wire format of ROS 2
// messages in rosbag2 (.db3) and MCAP files.
//
// Why hand-written: Debian 12 packages no ROS 2 (no rclcpp, rosbag2 or rosidl typesupport)
// and no stand-alone CDR library (Fast-CDR is not packaged), and the ROS 1 serialisation in
// Debian's roscpp_serialization is a different, unaligned format. The subset ROS 2 needs is
// small: a 4-byte encapsulation header (0x00 0x00 big endian, 0x00 0x01 little endian; the
// options bytes are ignored), then primitives aligned to their own size (1, 2, 4, 8 bytes)
// relative to the end of that header, strings as a uint32 length that counts the NUL, and
// sequences as a uint32 element count.
//
// Every read checks the bounds; the first failure makes the reader "bad" and every later
// read return false, so decoders check once at the end.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace agrimap::io {

class CdrReader {
 public:
  // `data` must stay alive while the reader is used. Parses the encapsulation header.
  CdrReader(const std::uint8_t* data, std::size_t size);
  bool ok() const { return ok_; }
  bool big_endian() const { return big_endian_; }
  const std::string& error() const { return error_; }
  std::size_t remaining() const { return ok_ ? size_ - pos_ : 0; }

  bool read(std::uint8_t* v);
  bool read(std::int8_t* v);
  bool read(bool* v);
  bool read(std::uint16_t* v);
  bool read(std::uint32_t* v);
  bool read(std::int32_t* v);
  bool read(std::uint64_t* v);
  bool read(float* v);
  bool read(double* v);
  bool read(std::string* v);  // uint32 length including the NUL, then the bytes
  // A sequence length, checked against the bytes left for elements of `element_size`.
  bool read_length(std::uint32_t* n, std::size_t element_size);
  // A float32 / float64 sequence, or a fixed-size array of `n` doubles.
  bool read(std::vector<float>* v);
  bool read_doubles(double* out, std::size_t n);
  // A uint8 sequence (opaque bytes, e.g. PointCloud2 data).
  bool read(std::vector<std::uint8_t>* v);

 private:
  bool fail(const std::string& what);
  bool take(std::size_t size, std::size_t align, const std::uint8_t** p);
  template <class T>
  bool read_scalar(T* v);

  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t pos_ = 4;  // just after the encapsulation header
  bool big_endian_ = false;
  bool ok_ = true;
  std::string error_;
};

}  // namespace agrimap::io
