#include "model/roi.h"

#include <gtest/gtest.h>

namespace agrimap {
namespace {

TEST(Roi, RoundTripsThroughText) {
  Roi r;
  r.min_x = -1.5, r.min_y = -2, r.min_z = 0.5, r.max_x = 3, r.max_y = 4.25, r.max_z = 1.5;
  r.range_min = 0.2, r.range_max = 15;
  auto back = parse_roi(to_string(r));
  ASSERT_TRUE(back.ok()) << back.error();
  EXPECT_EQ(*back, r);
}

TEST(Roi, RejectsMalformedText) {
  EXPECT_NE(parse_roi("1,2,3").error().find("6 or 8"), std::string::npos);
  EXPECT_NE(parse_roi("1,2,3,4,5,x").error().find("'x'"), std::string::npos);
  EXPECT_FALSE(parse_roi("1,2,3,4,5,nan").ok());
}

TEST(Roi, ContainsHonoursBoxAndRange) {
  Roi r;
  r.min_z = 0.5, r.max_z = 1.5, r.range_min = 0.2, r.range_max = 15;
  EXPECT_TRUE(r.contains(1, 0, 1));
  EXPECT_FALSE(r.contains(1, 0, 0.4));  // below the height band
  EXPECT_FALSE(r.contains(0.1, 0, 1));  // too close
  EXPECT_FALSE(r.contains(20, 0, 1));   // too far
  EXPECT_EQ(check_roi(r), "");
  r.min_z = 2;
  EXPECT_NE(check_roi(r), "");
}

}  // namespace
}  // namespace agrimap
