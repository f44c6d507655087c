#include "io/read_ahead.h"

#include <algorithm>

namespace agrimap::io {

ReadAhead::ReadAhead(const std::vector<std::vector<double>>& stamps, Decoder decode,
                     ReadAheadOptions options, const std::vector<int>& tie_rank)
    : decode_(std::move(decode)),
      options_(options),
      at_(stamps.size()),
      last_(stamps.size(), 0.0),
      last_index_(stamps.size(), 0),
      asked_(stamps.size(), false),
      dense_(stamps.size(), false) {
  for (std::size_t s = 0; s < stamps.size(); ++s) {
    for (std::size_t i = 0; i < stamps[s].size(); ++i) order_.push_back({stamps[s][i], s, i});
  }
  auto rank = [&](std::size_t s) { return s < tie_rank.size() ? tie_rank[s] : 0; };
  std::stable_sort(order_.begin(), order_.end(), [&](const Slot& a, const Slot& b) {
    if (a.stamp != b.stamp) return a.stamp < b.stamp;
    return rank(a.stream) < rank(b.stream);
  });
  for (std::size_t s = 0; s < stamps.size(); ++s) at_[s].resize(stamps[s].size());
  for (std::size_t p = 0; p < order_.size(); ++p) at_[order_[p].stream][order_[p].index] = p;
}

// A message the walk decodes: its stream is read message after message, and it lies (at most
// `span`) after that stream's latest request, where the stream's next requests go. A stream
// read sparsely (every n-th message, a jump) never has the messages in between decoded.
bool ReadAhead::recent(const Slot& s) const {
  const double ahead = s.stamp - last_[s.stream];
  return dense_[s.stream] && ahead >= 0.0 && ahead <= options_.span;
}

void ReadAhead::keep(std::size_t position, Decoded d) {
  bytes_ += d.product.bytes();
  kept_.emplace(position, std::move(d));
  fifo_.push_back(position);
  while (bytes_ > options_.budget_bytes && fifo_.size() > 1) {
    auto it = kept_.find(fifo_.front());
    bytes_ -= it->second.product.bytes();
    kept_.erase(it);
    fifo_.pop_front();
  }
}

ReadAhead::Decoded ReadAhead::fetch(std::size_t stream, std::size_t index) {
  const std::size_t pos = at_.at(stream).at(index);
  const double stamp = order_[pos].stamp;
  dense_[stream] =
      asked_[stream] && (index == last_index_[stream] + 1 || index == last_index_[stream]);
  asked_[stream] = true;
  last_[stream] = stamp;
  last_index_[stream] = index;
  if (auto it = kept_.find(pos); it != kept_.end()) return it->second;
  // Walk forward only over a short stretch: a long jump decodes just the message asked for.
  if (pos >= cursor_ && cursor_ < order_.size() && stamp - order_[cursor_].stamp <= options_.span) {
    for (std::size_t q = cursor_; q < pos; ++q) {
      if (!recent(order_[q]) || kept_.count(q)) continue;
      ++decodes_;
      keep(q, decode_(order_[q].stream, order_[q].index));
    }
  }
  ++decodes_;
  Decoded d = decode_(stream, index);
  keep(pos, d);
  cursor_ = pos + 1;
  return d;
}

}  // namespace agrimap::io
