#include "bench_runs.h"

#include <sched.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>

#include "greenhouse_pipeline.h"
#include "io/dataset.h"
#include "model/odometry.h"
#include "pipeline/exportable.h"
#include "pipeline/session.h"

namespace agrimap::afpcp::bench {

namespace fs = std::filesystem;
using pipeline::RunState;
using pipeline::Session;

Status simulate_greenhouse(const std::string& dir, const pipeline::ParamValues& params) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) return Error{dir + ": cannot create folder (" + ec.message() + ")"};
  Session s(agrisim::make_greenhouse_pipeline(),
            std::make_shared<pipeline::MemoryFrameSource>(
                std::vector<pipeline::MemoryFrameSource::Frame>{{0.0, {}}}));
  if (auto issues = s.set_params(params); !issues.empty()) {
    return Error{"simulate: parameter '" + issues[0].key + "': " + issues[0].message};
  }
  const auto out = s.run();
  if (out.state != RunState::kDone) return Error{"simulate: " + out.error};
  const auto* rec = s.products().at("recording").get<pipeline::ExportablePtr>();
  if (!rec) return Error{"simulate: no recording"};
  auto files = (*rec)->write(dir, s.context());
  if (!files.ok()) return Error{files.error()};
  return {};
}

Expected<RunOutput> run_pipeline(const std::shared_ptr<const pipeline::PipelineDef>& def,
                                 const std::string& input, const pipeline::ParamValues& params) {
  auto ds = io::open_dataset(input);
  if (!ds.ok()) return Error{ds.error()};
  auto src = io::make_frame_source(*ds, *def);
  if (!src.ok()) return Error{src.error()};
  Session s(def, *src);
  pipeline::ParamValues all = def->defaults();
  for (const auto& [k, v] : params) all[k] = v;
  if (auto issues = s.set_params(all); !issues.empty()) {
    return Error{def->id + ": parameter '" + issues[0].key + "': " + issues[0].message};
  }
  RunOutput r;
  const auto t0 = std::chrono::steady_clock::now();
  const auto out = s.run();
  r.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (out.state != RunState::kDone) return Error{def->id + " on " + input + ": " + out.error};
  if (const auto* t = s.products().at("trajectory").get<Trajectory>()) r.trajectory = *t;
  if (const auto* m = s.products().at("map").get<OccupancyGrid>()) r.map = *m;
  r.frames = s.frames_done();
  if (r.trajectory.size() > 1) {
    r.data_time = r.trajectory.poses.back().stamp - r.trajectory.poses.front().stamp;
  }
  for (const auto& w : s.context().warnings()) r.warnings.push_back(w.message);
  for (const auto& st : s.stats()) r.step_seconds[st.id] = st.total_ms * 1e-3;
  r.metrics = s.context().metrics();
  return r;
}

Expected<Trajectory> read_poses(const std::string& input, const std::string& stream) {
  auto ds = io::open_dataset(input);
  if (!ds.ok()) return Error{ds.error()};
  pipeline::Context ctx;
  Trajectory t;
  bool found = false;
  for (const auto& st : (*ds)->streams()) {
    if (st.name != stream) continue;
    found = true;
    for (std::size_t i = 0; i < st.count; ++i) {
      auto p = (*ds)->read(st.name, i, ctx);
      if (!p.ok()) return Error{p.error()};
      if (const auto* o = p->get<Odometry>()) {
        t.poses.push_back(Pose3::from(o->stamp, o->position, o->orientation));
      } else if (const auto* q = p->get<StampedPose2>()) {
        t.poses.push_back(Pose3::from(
            q->stamp, {q->pose.x, q->pose.y, 0.0},
            Eigen::Quaterniond(Eigen::AngleAxisd(q->pose.yaw, Eigen::Vector3d::UnitZ()))));
      }
    }
  }
  if (!found) return Error{input + ": no stream '" + stream + "'"};
  return t;
}

TrinaryCounts trinary_counts(const OccupancyGrid& g) {
  TrinaryCounts c;
  for (const auto v : g.data) {
    if (v < 0) {
      ++c.unknown;
    } else if (v > 65) {
      ++c.occupied;
    } else if (v < 19.6) {
      ++c.free;
    } else {
      ++c.unknown;
    }
  }
  return c;
}

Status write_map_png(const OccupancyGrid& g, const std::string& path, const Trajectory* traj) {
  if (!g.valid() || g.width() == 0) return Error{path + ": the map is empty"};
  // Whole pixels per cell so that small maps are still readable (about 600 px across).
  const int k = std::max(1, 600 / std::max(g.width(), g.height()));
  cv::Mat img(k * g.height(), k * g.width(), CV_8UC3);
  auto paint = [&](int cx, int cy, const cv::Vec3b& c) {
    for (int dy = 0; dy < k; ++dy) {
      for (int dx = 0; dx < k; ++dx)
        img.at<cv::Vec3b>(k * (g.height() - 1 - cy) + dy, k * cx + dx) = c;
    }
  };
  for (int y = 0; y < g.height(); ++y) {
    for (int x = 0; x < g.width(); ++x) {
      const int v = g.at(x, y);
      const auto c = static_cast<std::uint8_t>(v < 0 ? 205 : v > 65 ? 0 : v < 19.6 ? 254 : 205);
      paint(x, y, cv::Vec3b(c, c, c));
    }
  }
  if (traj) {
    const auto& o = g.geometry.origin;  // unrotated grids only (what afpcp_slam makes)
    for (const auto& p : traj->poses) {
      const int cx = static_cast<int>(std::floor((p.position().x() - o.x) / g.resolution()));
      const int cy = static_cast<int>(std::floor((p.position().y() - o.y) / g.resolution()));
      if (cx >= 0 && cy >= 0 && cx < g.width() && cy < g.height()) {
        paint(cx, cy, cv::Vec3b(40, 40, 220));  // BGR red
      }
    }
  }
  try {
    if (!cv::imwrite(path, img)) return Error{path + ": cannot write the PNG"};
  } catch (const cv::Exception& e) {
    return Error{path + ": " + e.what()};
  }
  return {};
}

Expected<ChildRun> run_child_on_one_core(const std::vector<std::string>& command) {
  if (command.empty()) return Error{"run_child_on_one_core: no command"};
  // The peak RSS comes from GNU time (Debian `time`): a process forked from this benchmark
  // starts with this process's resident set, which Linux keeps in the child's ru_maxrss across
  // exec, so wait4's figure would be this process's size. time's own child is forked from a
  // small process. CPU time stays wait4's (time and its child).
  const std::string rss_file = "/tmp/afpcp_bench_rss." + std::to_string(getpid());
  std::vector<std::string> argv{"/usr/bin/time", "-f", "%M", "-o", rss_file};
  argv.insert(argv.end(), command.begin(), command.end());
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const auto t0 = std::chrono::steady_clock::now();
  const pid_t pid = fork();
  if (pid < 0) return Error{"fork failed"};
  if (pid == 0) {
    cpu_set_t set;
    CPU_ZERO(&set);
    CPU_SET(0, &set);
    sched_setaffinity(0, sizeof(set), &set);
    execv(args[0], args.data());
    _exit(127);
  }
  int status = 0;
  rusage ru{};
  if (wait4(pid, &status, 0, &ru) < 0) return Error{"wait4 failed for " + argv[0]};
  ChildRun r;
  r.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.cpu = static_cast<double>(ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) +
          1e-6 * static_cast<double>(ru.ru_utime.tv_usec + ru.ru_stime.tv_usec);
  if (r.exit_code == 127) return Error{argv[0] + " " + command[0] + ": cannot execute"};
  // The last word of time's output (a failing command adds a line before it).
  std::string word, last;
  for (std::ifstream in(rss_file); in >> word;) last = word;
  std::filesystem::remove(rss_file);
  char* end = nullptr;
  const double kb = std::strtod(last.c_str(), &end);
  if (last.empty() || *end != '\0') return Error{rss_file + ": no peak RSS from time"};
  r.max_rss_mb = kb / 1024.0;
  return r;
}

}  // namespace agrimap::afpcp::bench
