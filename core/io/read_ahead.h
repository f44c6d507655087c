// Sequential read-ahead over a recording whose reader keeps only one decompressed block in
// memory (rosbag_storage keeps the last decompressed chunk of a ROS 1 bag).
//
// A pipeline reads its primary stream frame by frame and, for a windowed input, the secondary
// messages up to a little after each frame (odometry 0.25 s ahead). Read one message at a time,
// that pattern jumps between chunks: the frame's cloud, the odometry in the next chunk, back to
// the next cloud, so every chunk was decompressed (and its XXH32 checksums run) three times.
// ReadAhead walks the messages of all streams in stamp order (the order the bag stores them)
// with a cursor: a request ahead of the cursor decodes, on the way, the messages of the streams
// read message after message that lie just after that stream's latest request, so each chunk
// is decompressed once; the decoded messages stay in a small FIFO that later requests (the
// overlapping odometry windows) are served from. A stream read sparsely (every n-th message)
// and a request far from the cursor (a jump in the GUI) decode only what they ask for.
#pragma once

#include <cstddef>
#include <deque>
#include <functional>
#include <string>
#include <unordered_map>
#include <vector>

#include "pipeline/product.h"

namespace agrimap::io {

struct ReadAheadOptions {
  double span = 1.0;                                 // [s] how far the cursor may be walked forward
  std::size_t budget_bytes = std::size_t{64} << 20;  // decoded messages kept at most
};

class ReadAhead {
 public:
  // One decoded message: a product, or an error naming the message, plus warnings to be
  // reported when it is handed out (not when it was decoded ahead).
  struct Decoded {
    pipeline::Product product;
    std::string error;
    std::vector<std::string> warnings;
  };
  using Decoder = std::function<Decoded(std::size_t stream, std::size_t index)>;

  // stamps[s]: the stamps [s] of stream s's messages, sorted. `decode` reads one message.
  // Messages with equal stamps are walked in the order of tie_rank[s] (lower first; empty:
  // stream order), which should be the order the file stores them in.
  ReadAhead(const std::vector<std::vector<double>>& stamps, Decoder decode,
            ReadAheadOptions options = {}, const std::vector<int>& tie_rank = {});

  // Message `index` of `stream`, decoded once however often and in whichever order asked for
  // while it stays in the FIFO. Not thread-safe: the caller serialises (as for the bag).
  Decoded fetch(std::size_t stream, std::size_t index);

  std::size_t decodes() const { return decodes_; }  // calls of the decoder so far
  std::size_t bytes() const { return bytes_; }      // held by the FIFO

 private:
  struct Slot {
    double stamp;
    std::size_t stream, index;
  };
  bool recent(const Slot& s) const;
  void keep(std::size_t position, Decoded d);

  Decoder decode_;
  ReadAheadOptions options_;
  std::vector<Slot> order_;                   // every message in stamp order
  std::vector<std::vector<std::size_t>> at_;  // stream -> index -> position in order_
  std::vector<double> last_;                  // stream -> stamp of its latest request
  std::vector<std::size_t> last_index_;       // stream -> index of its latest request
  std::vector<bool> asked_;                   // stream -> requested at least once
  std::vector<bool> dense_;  // stream -> its latest request was the message after the one before
  std::size_t cursor_ = 0;   // next position the walk decodes
  std::unordered_map<std::size_t, Decoded> kept_;  // by position
  std::deque<std::size_t> fifo_;                   // positions in kept_, oldest first
  std::size_t bytes_ = 0, decodes_ = 0;
};

}  // namespace agrimap::io
