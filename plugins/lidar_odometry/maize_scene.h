// Test helper: an agrisim maize run written as a bag (maize.bag, ground_truth.tum) into a
// temporary folder, once per set of simulator parameters within a test binary.
#pragma once

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <map>
#include <string>

#include "maize_pipeline.h"
#include "pipeline/exportable.h"
#include "pipeline/session.h"

namespace agrimap::lidar_odometry {

// `key` names the run (it is the cache key); `values` are agrisim maize's parameters.
inline std::filesystem::path simulate_maize(const std::string& key,
                                            const pipeline::ParamValues& values) {
  static std::map<std::string, std::filesystem::path> runs;
  if (auto it = runs.find(key); it != runs.end()) return it->second;
  namespace fs = std::filesystem;
  const fs::path d = fs::temp_directory_path() /
                     ("lio_" + key + "_" +
                      std::to_string(std::chrono::steady_clock::now().time_since_epoch().count()));
  fs::create_directories(d);
  pipeline::Session s(agrisim::make_maize_pipeline(),
                      std::make_shared<pipeline::MemoryFrameSource>(
                          std::vector<pipeline::MemoryFrameSource::Frame>{{0.0, {}}}));
  EXPECT_TRUE(s.set_params(values).empty());
  EXPECT_EQ(s.run().state, pipeline::RunState::kDone);
  const auto* rec = s.products().at("recording").get<pipeline::ExportablePtr>();
  EXPECT_TRUE((*rec)->write(d.string(), s.context()).ok());
  return runs[key] = d;
}

}  // namespace agrimap::lidar_odometry
