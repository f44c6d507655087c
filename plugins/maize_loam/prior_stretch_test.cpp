// The prior-kept sweeps are folded into stretches: one warning per stretch, after it ends,
// with its span, its count by reason and the prior; registered sweeps inside a turn (fewer
// than kStretchGap in a row) do not split it.
#include "prior_stretch.h"

#include <gtest/gtest.h>

namespace agrimap::maize {
namespace {

// Runs `kinds` (one sweep each, 0.1 s apart from t = 5 s) and collects the warnings.
std::vector<std::string> run(const std::vector<PriorReason>& kinds, PriorStretch* s) {
  std::vector<std::string> out;
  for (std::size_t k = 0; k < kinds.size(); ++k) {
    auto w = advance(s, static_cast<int>(k), 5.0 + 0.1 * static_cast<double>(k), kinds[k],
                     "wheel odometry");
    if (!w.empty()) out.push_back(w);
  }
  return out;
}

constexpr auto N = PriorReason::kNone;
constexpr auto T = PriorReason::kTurning;
constexpr auto F = PriorReason::kFewMatches;
constexpr auto J = PriorReason::kJump;

TEST(PriorStretch, ATurnIsOneWarningNamingItsSpanAndReasons) {
  PriorStretch s;
  // Registered, then a turn of 6 sweeps with 2 registered inside it, then registered again.
  const auto w = run({N, N, T, T, T, N, N, T, T, F, N, N, N, N, N, N}, &s);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_EQ(w[0],
            "sweeps 2-9 (0.2-0.9 s): 6 of 8 kept the motion prior (wheel odometry): 5 turning "
            "faster than max_turn, 1 with too few stalks matched; the trajectory there is dead "
            "reckoning");
  EXPECT_EQ(s.run_sweeps, 6);
  EXPECT_EQ(s.run_stretches, 1);
  EXPECT_EQ(open_stretch_summary(s), "");
}

TEST(PriorStretch, FiveRegisteredSweepsEndAStretchAndASingleSweepIsNamedAlone) {
  PriorStretch s;
  const auto w = run({J, N, N, N, N, N, J, N}, &s);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_EQ(w[0],
            "sweep 0 (0.0 s) kept the motion prior (wheel odometry): 1 with the stalk match "
            "refused as a jump; the trajectory there is dead reckoning");
  // The second one is still open at the end of the run: its summary is for the last step.
  EXPECT_EQ(open_stretch_summary(s),
            "sweep 6 (0.6 s) kept the motion prior (wheel odometry): 1 with the stalk match "
            "refused as a jump; the trajectory there is dead reckoning");
  EXPECT_EQ(s.run_sweeps, 2);
  EXPECT_EQ(s.run_stretches, 2);
}

}  // namespace
}  // namespace agrimap::maize
