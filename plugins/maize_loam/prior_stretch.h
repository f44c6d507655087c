// Sweeps on which odometry keeps the motion prior come in stretches (a headland turn, a gap in
// the row, a run of sparse stalks). The Log warns once per stretch, when it has ended, instead
// of once per sweep (a headland turn alone was ~20 warnings, a 95-day run ~700); every sweep's
// own reason stays in the debug lines. A stretch ends after kStretchGap registered sweeps in a
// row, so a few sweeps registered inside a turn do not split it.
#pragma once

#include <array>
#include <string>

namespace agrimap::maize {

enum class PriorReason { kNone, kTurning, kFewMatches, kJump };

inline constexpr int kStretchGap = 5;  // registered sweeps in a row that end a stretch

// The open stretch (if any) and the run's totals.
struct PriorStretch {
  double run_start = -1.0;  // stamp of the first sweep [s]; < 0 before it
  std::string prior;        // what the prior was in the open stretch
  int first = -1;           // sweep index where the open stretch began; -1: none open
  double first_stamp = 0.0, last_stamp = 0.0;
  int last = -1;                          // the stretch's last sweep that kept the prior
  int registered_since = 0;               // registered sweeps since `last`
  std::array<int, 3> by_reason{};         // sweeps of the open stretch: turning, few matches, jump
  int run_sweeps = 0, run_stretches = 0;  // over the run so far (open stretch included)
};

// Advances `s` by sweep `frame` at `stamp` (`reason` kNone: the sweep was registered) and
// returns the warning for a stretch that has just ended, else "". `prior` names the prior
// ("wheel odometry").
std::string advance(PriorStretch* s, int frame, double stamp, PriorReason reason,
                    const std::string& prior);

// The warning for the stretch still open at the end of the run ("" if none).
std::string open_stretch_summary(const PriorStretch& s);

}  // namespace agrimap::maize
