#include "report.h"

#include "model/trajectory.h"
#include "pipeline/param_json.h"
#include "pipeline/version.h"

namespace agrimap::cli {

using nlohmann::json;

json make_report(const pipeline::Session& session, const pipeline::RunOutcome& outcome,
                 const std::vector<ReportInput>& inputs, const std::vector<ReportProduct>& products,
                 double wall_seconds) {
  const auto& def = session.pipeline();
  json steps = json::array();
  for (const auto& st : session.stats()) {
    steps.push_back({{"id", st.id},
                     {"executions", st.executions},
                     {"cache_hits", st.cache_hits},
                     {"total_ms", st.total_ms},
                     {"mean_ms", st.executions ? st.total_ms / double(st.executions) : 0.0}});
  }
  json warnings = json::array();
  for (const auto& w : const_cast<pipeline::Session&>(session).context().warnings()) {
    warnings.push_back(
        {{"level", pipeline::level_name(w.level)}, {"source", w.source}, {"message", w.message}});
  }
  json metrics = json::object();
  for (const auto& [key, value] : const_cast<pipeline::Session&>(session).context().metrics()) {
    metrics[key] = value;
  }
  // What every run has: frames and time; and every trajectory it made (SLAM, odometry).
  metrics["run.frames"] = session.frames_done();
  metrics["run.wall_time_s"] = wall_seconds;
  if (wall_seconds > 0.0) metrics["run.frames_per_s"] = session.frames_done() / wall_seconds;
  for (const auto& [name, product] : session.products()) {
    const auto* t = product.get<Trajectory>();
    if (!t || t->empty()) continue;
    metrics[name + ".poses"] = t->size();
    metrics[name + ".path_length_m"] = t->path_length();
    metrics[name + ".duration_s"] = t->poses.back().stamp - t->poses.front().stamp;
  }
  json ins = json::array();
  for (const auto& in : inputs) ins.push_back({{"path", in.path}, {"hash", in.hash}});
  json prods = json::array();
  for (const auto& p : products) {
    prods.push_back({{"name", p.name}, {"file", p.file}, {"type", p.type}});
  }
  return {{"agrimap_version", kVersion},
          {"pipeline", {{"id", def.id}, {"version", def.version}, {"plugin", def.plugin_id}}},
          {"state", pipeline::state_name(outcome.state)},
          {"error", outcome.error},
          {"frames", session.frames_done()},
          {"inputs", ins},
          {"parameters", pipeline::values_to_json(session.params())},
          {"steps", steps},
          {"warnings", warnings},
          {"products", prods},
          {"metrics", metrics},
          {"wall_time_s", wall_seconds}};
}

}  // namespace agrimap::cli
