#include "quality_report.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "model/atomic_file.h"

namespace agrimap::afpcp {
namespace {

constexpr std::size_t kListed = 20;  // stretches named one by one in the Log

class QualityTable : public pipeline::Exportable {
 public:
  explicit QualityTable(std::string csv) : csv_(std::move(csv)) {}
  Expected<std::vector<std::string>> write(const std::string& dir,
                                           pipeline::Context&) const override {
    const std::string name = "match_quality.csv";
    if (auto s = write_file_atomically((std::filesystem::path(dir) / name).string(), csv_);
        !s.ok()) {
      return Error{s.error()};
    }
    return std::vector<std::string>{name};
  }
  std::size_t bytes() const override { return sizeof(*this) + csv_.size(); }

 private:
  std::string csv_;
};

}  // namespace

pipeline::ExportablePtr report_match_quality(const LocalSlamState& state,
                                             const PoseGraphResult& graph,
                                             const DoubtOptions& doubt, pipeline::Context& ctx) {
  std::vector<MatchQuality> q;
  std::vector<double> stamps;
  std::string csv = "node,stamp,x,y,yaw,score,runner_up,margin,conflict_share,measured,doubtful\n";
  double min_margin = 1.0;
  int doubtful = 0;
  for (std::size_t k = 0; k < state.nodes.size(); ++k) {
    const Node& n = state.nodes[k];
    q.push_back(n.quality);
    stamps.push_back(n.stamp);
    const Pose2 p = k < graph.node_poses.size() ? graph.node_poses[k] : n.local_pose;
    const bool d = is_doubtful(n.quality, doubt);
    doubtful += d ? 1 : 0;
    if (n.quality.measured) min_margin = std::min(min_margin, n.quality.margin);
    char line[256];
    std::snprintf(line, sizeof line, "%zu,%.6f,%.4f,%.4f,%.5f,%.4f,%.4f,%.4f,%.3f,%d,%d\n", k,
                  n.stamp, p.x, p.y, p.yaw, n.quality.score, n.quality.runner_up, n.quality.margin,
                  n.quality.conflict_share, n.quality.measured ? 1 : 0, d ? 1 : 0);
    csv += line;
  }
  const auto stretches = doubtful_stretches(q, doubt);
  for (std::size_t i = 0; i < std::min(stretches.size(), kListed); ++i) {
    ctx.warn(describe(stretches[i], stamps));
  }
  if (stretches.size() > kListed) {
    ctx.warn(std::to_string(stretches.size() - kListed) +
             " more doubtful stretches (match_quality.csv lists every node)");
  }
  ctx.metric("doubtful_nodes", doubtful);
  ctx.metric("doubtful_stretches", static_cast<double>(stretches.size()));
  ctx.metric("min_margin", min_margin);
  return std::make_shared<QualityTable>(std::move(csv));
}

}  // namespace agrimap::afpcp
