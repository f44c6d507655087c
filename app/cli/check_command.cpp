// `agrimap-cli check PROJECT --out DIR --expect EXPECT.json`: runs the project as `run` does,
// measures the run against the expectations (check_expect.h) and gates on them: exit 0 when
// every threshold holds, 1 with one line per failed threshold otherwise, 2 for bad usage or
// input. Writes DIR/check.junit.xml (JUnit, one test case per threshold, which CI systems
// display) and DIR/check.md (a Markdown summary with the map as DIR/map.png).
#include <CLI/CLI.hpp>

#include <filesystem>
#include <iostream>
#include <sstream>

#include "check_expect.h"
#include "commands.h"
#include "eval_inputs.h"
#include "io/atomic_file.h"
#include "io/grid/geotiff_writer.h"

namespace agrimap::cli {
namespace {

namespace fs = std::filesystem;

struct CheckOptions {
  RunOptions run;
  std::string expect;
};

std::string xml_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string junit(const std::string& suite, const std::vector<Verdict>& verdicts, int run_code) {
  std::size_t failures = run_code == 0 ? 0 : 1;
  for (const auto& v : verdicts) failures += v.pass ? 0 : 1;
  std::ostringstream x;
  x << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    << "<testsuite name=\"" << xml_escape(suite) << "\" tests=\"" << verdicts.size() + 1
    << "\" failures=\"" << failures << "\">\n";
  x << "  <testcase classname=\"" << xml_escape(suite) << "\" name=\"run\">";
  if (run_code != 0) {
    x << "<failure message=\"the run failed (exit " << run_code << ")\"/>";
  }
  x << "</testcase>\n";
  for (const auto& v : verdicts) {
    x << "  <testcase classname=\"" << xml_escape(suite) << "\" name=\""
      << xml_escape(v.threshold.name) << "\">";
    if (!v.pass) x << "<failure message=\"" << xml_escape(v.reason) << "\"/>";
    x << "</testcase>\n";
  }
  x << "</testsuite>\n";
  return x.str();
}

std::string markdown(const std::string& project, const std::vector<Verdict>& verdicts, int run_code,
                     bool map_png) {
  std::ostringstream m;
  bool all = run_code == 0;
  for (const auto& v : verdicts) all = all && v.pass;
  m << "# agrimap check: " << (all ? "passed" : "FAILED") << "\n\n"
    << "Project `" << project << "`" << (run_code == 0 ? "" : ": the run failed") << ".\n\n"
    << "| threshold | limit | measured | result |\n|---|---:|---:|---|\n";
  for (const auto& v : verdicts) {
    m << "| `" << v.threshold.name << "` | " << v.threshold.limit << " | "
      << (v.measured ? format_number(v.value) : std::string("–")) << " | "
      << (v.pass ? "pass" : "**fail**: " + v.reason) << " |\n";
  }
  if (map_png) m << "\n![The map of this run](map.png)\n";
  return m.str();
}

int check_command(const CheckOptions& o) {
  auto expect = read_expectations(o.expect);
  if (!expect.ok()) return print_error(expect.error()), 2;
  const int run_code = run_command(o.run);
  if (run_code == 2 || run_code == 130) return run_code;  // bad input, or cancelled
  std::vector<std::string> problems;
  const auto metrics =
      run_code == 0 ? measure(*expect, o.run.out, &problems) : std::map<std::string, double>{};
  const auto verdicts = judge(*expect, metrics, problems);
  // The map picture for the summary, from the exported map.
  bool map_png = false;
  const fs::path yaml = fs::path(o.run.out) / "map.yaml", tif = fs::path(o.run.out) / "map.tif";
  const fs::path map_file = fs::exists(tif) ? tif : yaml;
  if (run_code == 0 && fs::exists(map_file)) {
    auto grid = read_map_file(map_file.string());
    map_png =
        grid.ok() && io::write_map_png(*grid, (fs::path(o.run.out) / "map.png").string()).ok();
  }
  const std::string suite = fs::path(o.run.project).filename().string();
  for (const auto& [file, text] :
       {std::pair<std::string, std::string>{"check.junit.xml", junit(suite, verdicts, run_code)},
        {"check.md", markdown(o.run.project, verdicts, run_code, map_png)}}) {
    if (auto s = io::write_file_atomically((fs::path(o.run.out) / file).string(), text); !s.ok()) {
      return print_error(s.error()), 1;
    }
  }
  int failed = run_code == 0 ? 0 : 1;
  if (run_code != 0) std::cout << "FAIL run: exit " << run_code << "\n";
  for (const auto& v : verdicts) {
    std::cout << (v.pass ? "pass " : "FAIL ") << v.reason << "\n";
    failed += v.pass ? 0 : 1;
  }
  if (failed) {
    print_error(std::to_string(failed) + " of " + std::to_string(verdicts.size()) +
                " thresholds failed" + (run_code == 0 ? "" : " (the run failed)"));
  }
  return failed ? 1 : 0;
}

}  // namespace

Subcommand add_check_command(CLI::App& app) {
  auto opt = std::make_shared<CheckOptions>();
  auto* cmd = app.add_subcommand(
      "check", "Run a project and gate on its metrics: exit 0 when every threshold holds");
  cmd->add_option("project", opt->run.project, "Project file (.json)")->required();
  cmd->add_option("--expect", opt->expect, "Expectations file (.json): reference, thresholds")
      ->required();
  cmd->add_option("--out", opt->run.out, "Output folder: products, report.json, check.*")
      ->required();
  cmd->add_flag("--quiet,-q", opt->run.quiet, "No progress on stderr");
  return {cmd, [opt] { return check_command(*opt); }};
}

}  // namespace agrimap::cli
