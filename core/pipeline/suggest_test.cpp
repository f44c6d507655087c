#include "pipeline/suggest.h"

#include <gtest/gtest.h>

namespace agrimap::pipeline {
namespace {

const std::vector<std::string> kPipelines{"afpcp", "cartographer2d_scan", "cloud_preprocess",
                                          "hector", "phasecorr"};

TEST(Suggest, TyposFindTheirName) {
  EXPECT_EQ(closest_name("phasecor", kPipelines), "phasecorr");  // a deletion
  EXPECT_EQ(closest_name("hecotr", kPipelines), "hector");       // a swap
  EXPECT_EQ(closest_name("AFPCP", kPipelines), "afpcp");         // case
  EXPECT_EQ(closest_name("cartographer_scan", kPipelines), "cartographer2d_scan");
  EXPECT_EQ(closest_name("cloud", kPipelines), "cloud_preprocess");  // a prefix
  EXPECT_EQ(did_you_mean("hectr", kPipelines), " (did you mean 'hector'?)");
}

TEST(Suggest, UnrelatedWordsFindNothing) {
  EXPECT_EQ(closest_name("loam", kPipelines), "");
  EXPECT_EQ(closest_name("xyz", kPipelines), "");
  EXPECT_EQ(closest_name("", kPipelines), "");
  EXPECT_EQ(did_you_mean("gicp", kPipelines), "");
  EXPECT_EQ(closest_name("run", {"plugins", "info", "eval", "simulate"}), "");
  EXPECT_EQ(closest_name("rn", {"run", "info"}), "run");
}

}  // namespace
}  // namespace agrimap::pipeline
