// Benchmark driver of the AF-PCP SLAM reproduction (issue 6): generates the agrisim greenhouse
// scenes, runs AF-PCP, the control group and the odometry against ground truth, runs the real
// 2D laser logs, times `agrimap-cli run` on one core, and prints docs/benchmarks/afpcp.md.
// scripts/bench-afpcp.sh is the documented way to run it.
//
// Usage: afpcp_bench --work DIR --img DIR --cli PATH --data DIR [--parts abcd] [--quick]
//        afpcp_bench --data DIR --parts r --log NAME [--log NAME ...] [--set KEY=VALUE ...]
//                    [--img DIR] [--header]   (the 2D robustness rows; bench/carmen_bench.sh)
#include <cstring>
#include <filesystem>
#include <iostream>
#include <string>

#include "bench_scenes.h"
#include "pipelines.h"

int main(int argc, char** argv) {
  using namespace agrimap::afpcp::bench;
  BenchOptions o;
  std::string parts = "abcd";
  bool header = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::cerr << "afpcp_bench: " << a << " needs a value\n";
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--work") {
      o.work = next();
    } else if (a == "--img") {
      o.img = next();
    } else if (a == "--img-link") {
      o.img_link = next();
    } else if (a == "--cli") {
      o.cli = next();
    } else if (a == "--data") {
      o.data = next();
    } else if (a == "--parts") {
      parts = next();
    } else if (a == "--quick") {
      o.quick = true;
    } else if (a == "--log") {
      o.logs.push_back(next());
    } else if (a == "--header") {
      header = true;
    } else if (a == "--set") {
      const std::string kv = next();
      const auto eq = kv.find('=');
      const auto def = agrimap::afpcp::make_scan_pipeline();
      const auto* spec = eq == std::string::npos ? nullptr : def->find_param(kv.substr(0, eq));
      auto v = spec ? agrimap::pipeline::parse_value(*spec, kv.substr(eq + 1))
                    : agrimap::Expected<agrimap::pipeline::ParamValue>(
                          agrimap::Error{"not KEY=VALUE of cartographer2d_scan"});
      if (!v.ok()) {
        std::cerr << "afpcp_bench: --set " << kv << ": " << v.error() << "\n";
        return 2;
      }
      o.overrides[kv.substr(0, eq)] = *v;
    } else {
      std::cerr << "afpcp_bench: unknown argument '" << a << "'\n";
      return 2;
    }
  }
  if (parts == "r") {  // the 2D robustness rows need only the data
    if (o.data.empty() || (o.logs.empty() && !header)) {
      std::cerr << "usage: afpcp_bench --data DIR --parts r [--header] --log NAME ...\n";
      return 2;
    }
    if (!o.img.empty()) std::filesystem::create_directories(o.img);
    if (header) std::cout << carmen_header();
    for (const auto& l : o.logs) std::cout << carmen_row(o, l) << std::flush;
    return 0;
  }
  if (o.work.empty() || o.img.empty() || o.cli.empty() || o.data.empty()) {
    std::cerr << "usage: afpcp_bench --work DIR --img DIR --cli PATH --data DIR [--img-link REL]"
                 " [--parts abcd] [--quick]\n";
    return 2;
  }
  if (o.img_link.empty()) o.img_link = o.img;
  std::filesystem::create_directories(o.work);
  std::filesystem::create_directories(o.img);
  try {
    if (parts.find('a') != std::string::npos) std::cout << lad_section(o) << std::flush;
    if (parts.find('b') != std::string::npos) std::cout << speed_section(o) << std::flush;
    if (parts.find('c') != std::string::npos) std::cout << real_data_section(o) << std::flush;
    if (parts.find('d') != std::string::npos) std::cout << timing_section(o) << std::flush;
  } catch (const std::exception& e) {
    std::cerr << "afpcp_bench: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
