#include "io/read_ahead.h"

#include <gtest/gtest.h>

#include <map>

namespace agrimap::io {
namespace {

// Stream 0: "clouds" at 10 Hz, stream 1: "odometry" at 50 Hz, stream 2: "imu" at 100 Hz that
// the reads below never ask for; 10 s each. The decoder counts its calls per message.
struct Fixture {
  std::vector<std::vector<double>> stamps{3};
  std::map<std::pair<std::size_t, std::size_t>, int> calls;
  Fixture() {
    for (int i = 0; i < 100; ++i) stamps[0].push_back(0.1 * i);
    for (int i = 0; i < 500; ++i) stamps[1].push_back(0.02 * i + 0.001);
    for (int i = 0; i < 1000; ++i) stamps[2].push_back(0.01 * i + 0.002);
  }
  ReadAhead make(ReadAheadOptions o = {}) {
    return ReadAhead(
        stamps,
        [this](std::size_t s, std::size_t i) {
          ++calls[{s, i}];
          ReadAhead::Decoded d;
          d.product = pipeline::Product::make(static_cast<double>(100000 * s + i), s);
          if (s == 1 && i == 7) d.error = "odometry #7 is corrupt";
          if (s == 0 && i == 3) d.warnings.push_back("cloud #3 dropped points");
          return d;
        },
        o);
  }
};

double value(const ReadAhead::Decoded& d) { return *d.product.get<double>(); }

// What DatasetFrameSource does for a pipeline with a windowed odometry input: each cloud, then
// the odometry from 0.1 s before to 0.25 s after it.
TEST(ReadAhead, FrameByFrameWindowsDecodeEveryMessageOnce) {
  Fixture f;
  auto ra = f.make();
  std::size_t served = 0;
  for (std::size_t c = 0; c < f.stamps[0].size(); ++c) {
    EXPECT_EQ(value(ra.fetch(0, c)), static_cast<double>(c));
    const double t = f.stamps[0][c];
    for (std::size_t o = 0; o < f.stamps[1].size(); ++o) {
      if (f.stamps[1][o] < t - 0.1 || f.stamps[1][o] > t + 0.25) continue;
      auto d = ra.fetch(1, o);
      ++served;
      if (o == 7) {
        EXPECT_EQ(d.error, "odometry #7 is corrupt");
      } else {
        EXPECT_EQ(value(d), 100000.0 + static_cast<double>(o));
      }
    }
  }
  EXPECT_GT(served, 3 * f.stamps[1].size());  // the windows overlap
  EXPECT_EQ(ra.decodes(), f.stamps[0].size() + f.stamps[1].size());
  for (const auto& [msg, n] : f.calls) {
    EXPECT_EQ(n, 1) << msg.first << " #" << msg.second;
    EXPECT_NE(msg.first, 2u);  // never asked for: never decoded
  }
}

TEST(ReadAhead, WarningsTravelWithTheMessage) {
  Fixture f;
  auto ra = f.make();
  ra.fetch(0, 0);
  ra.fetch(0, 1);  // clouds read one after another
  ra.fetch(1, 0);
  ra.fetch(1, 16);  // odometry at 0.321 s: the walk decodes clouds #2 and #3 on the way
  EXPECT_EQ((f.calls.count({0, 3})), 1u);
  const auto d = ra.fetch(0, 3);
  ASSERT_EQ(d.warnings.size(), 1u);
  EXPECT_EQ(d.warnings[0], "cloud #3 dropped points");
  EXPECT_EQ((f.calls[{0, 3}]), 1);
}

// Every 7th message of a stream (a sparse reader): nothing in between is decoded.
TEST(ReadAhead, ASparseReaderDecodesOnlyWhatItAsksFor) {
  Fixture f;
  auto ra = f.make();
  for (std::size_t i = 0; i < f.stamps[1].size(); i += 7) ra.fetch(1, i);
  for (std::size_t i = 0; i < f.stamps[0].size(); i += 3) ra.fetch(0, i);
  EXPECT_EQ(ra.decodes(), (f.stamps[1].size() + 6) / 7 + (f.stamps[0].size() + 2) / 3);
}

TEST(ReadAhead, StreamsReadOneAfterAnotherAreNotDecodedTwice) {
  Fixture f;
  auto ra = f.make();
  for (std::size_t i = 0; i < f.stamps[0].size(); ++i) ra.fetch(0, i);
  for (std::size_t i = 0; i < f.stamps[1].size(); ++i) ra.fetch(1, i);
  EXPECT_EQ(ra.decodes(), f.stamps[0].size() + f.stamps[1].size());
}

TEST(ReadAhead, AJumpDecodesOnlyWhatIsAskedForAndTheBudgetHolds) {
  Fixture f;
  ReadAheadOptions o;
  o.budget_bytes = 10 * sizeof(double);
  auto ra = f.make(o);
  ra.fetch(1, 0);
  EXPECT_EQ(value(ra.fetch(1, 400)), 100400.0);  // 8 s ahead
  EXPECT_EQ(ra.decodes(), 2u);
  for (std::size_t i = 401; i < 450; ++i) ra.fetch(1, i);
  EXPECT_LE(ra.bytes(), o.budget_bytes);
  // Evicted messages are decoded again, with the same result.
  EXPECT_EQ(value(ra.fetch(1, 401)), 100401.0);
  EXPECT_EQ((f.calls[{1, 401}]), 2);
}

// Equal stamps are walked in tie-rank order: with the cloud ranked first, the walk to odometry
// #2 decodes cloud #2 (stamped the same) on the way; ranked after it, it would not.
TEST(ReadAhead, EqualStampsFollowTheTieRank) {
  std::vector<std::vector<double>> stamps{{0.0, 0.1, 0.2}, {0.0, 0.1, 0.2}};
  std::vector<std::pair<std::size_t, std::size_t>> seen;
  auto make = [&](std::vector<int> rank) {
    return ReadAhead(
        stamps,
        [&](std::size_t s, std::size_t i) {
          seen.emplace_back(s, i);
          return ReadAhead::Decoded{pipeline::Product::make(1.0, 0), {}, {}};
        },
        {}, rank);
  };
  auto read = [](ReadAhead ra) {
    ra.fetch(0, 0);
    ra.fetch(1, 0);
    ra.fetch(1, 1);
    ra.fetch(0, 1);
    ra.fetch(0, 2);
  };
  using Seen = std::vector<std::pair<std::size_t, std::size_t>>;
  read(make({1, 0}));
  EXPECT_EQ(seen, (Seen{{0, 0}, {1, 0}, {1, 1}, {0, 1}, {1, 2}, {0, 2}}));
  seen.clear();
  read(make({0, 1}));
  EXPECT_EQ(seen, (Seen{{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0, 2}}));
}

}  // namespace
}  // namespace agrimap::io
