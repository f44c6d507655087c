// For pipeline tests: a memory source of one stream from a list of stamped messages, and a
// check that a session warned about something.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "pipeline/session.h"

namespace agrimap::pipeline::testing {

// One frame per message (anything with a `stamp` [s]) on the stream `name`.
template <typename Message>
std::shared_ptr<FrameSource> stream_source(const std::vector<Message>& messages,
                                           const std::string& name = "scan") {
  std::vector<MemoryFrameSource::Frame> frames;
  for (const auto& m : messages) frames.push_back({m.stamp, {{name, Product::make(m, 0)}}});
  return std::make_shared<MemoryFrameSource>(frames);
}

// Whether one of the session's warnings contains `text`.
inline bool warned(Session& s, const std::string& text) {
  for (const auto& w : s.context().warnings()) {
    if (w.message.find(text) != std::string::npos) return true;
  }
  return false;
}

}  // namespace agrimap::pipeline::testing
