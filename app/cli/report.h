// report.json of a headless run: parameters used, per-step timings, warnings, products and
// provenance (agrimap version, pipeline, input hashes).
#pragma once

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "pipeline/session.h"

namespace agrimap::cli {

struct ReportInput {
  std::string path;
  std::string hash;  // "xxh3:<hex>"
};

struct ReportProduct {
  std::string name, file, type;
};

nlohmann::json make_report(const pipeline::Session& session, const pipeline::RunOutcome& outcome,
                           const std::vector<ReportInput>& inputs,
                           const std::vector<ReportProduct>& products, double wall_seconds);

}  // namespace agrimap::cli
