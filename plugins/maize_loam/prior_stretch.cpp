#include "prior_stretch.h"

#include <cstdio>

namespace agrimap::maize {
namespace {

std::string seconds(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", s);
  return buf;
}

std::string summary(const PriorStretch& s) {
  static const char* kWhy[] = {"turning faster than max_turn", "with too few stalks matched",
                               "with the stalk match refused as a jump"};
  std::string why;
  int kept = 0;
  for (std::size_t i = 0; i < s.by_reason.size(); ++i) {
    kept += s.by_reason[i];
    if (s.by_reason[i] == 0) continue;
    why += (why.empty() ? "" : ", ") + std::to_string(s.by_reason[i]) + " " + kWhy[i];
  }
  const int n = s.last - s.first + 1;
  const std::string span =
      n == 1
          ? "sweep " + std::to_string(s.first) + " (" + seconds(s.first_stamp - s.run_start) + " s)"
          : "sweeps " + std::to_string(s.first) + "-" + std::to_string(s.last) + " (" +
                seconds(s.first_stamp - s.run_start) + "-" + seconds(s.last_stamp - s.run_start) +
                " s): " + std::to_string(kept) + " of " + std::to_string(n);
  return span + " kept the motion prior (" + s.prior + "): " + why +
         "; the trajectory there is dead reckoning";
}

}  // namespace

std::string advance(PriorStretch* s, int frame, double stamp, PriorReason reason,
                    const std::string& prior) {
  if (s->run_start < 0) s->run_start = stamp;
  if (reason == PriorReason::kNone) {
    if (s->first < 0 || ++s->registered_since < kStretchGap) return "";
    std::string ended = summary(*s);
    s->first = -1;
    s->by_reason = {};
    return ended;
  }
  if (s->first < 0) {
    s->first = frame;
    s->first_stamp = stamp;
    s->prior = prior;
    ++s->run_stretches;
  }
  s->last = frame;
  s->last_stamp = stamp;
  s->registered_since = 0;
  ++s->by_reason[static_cast<std::size_t>(reason) - 1];
  ++s->run_sweeps;
  return "";
}

std::string open_stretch_summary(const PriorStretch& s) { return s.first >= 0 ? summary(s) : ""; }

}  // namespace agrimap::maize
