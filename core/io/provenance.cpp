#include "io/provenance.h"

#include "pipeline/version.h"

namespace agrimap::io {
namespace {

// One line: newlines and tabs of pretty-printed JSON become spaces.
std::string one_line(std::string s) {
  for (auto& c : s) {
    if (c == '\n' || c == '\r' || c == '\t') c = ' ';
  }
  return s;
}

}  // namespace

std::string provenance_lines(const ExportProvenance& p) {
  std::string s =
      "agrimap_version: " + one_line(p.agrimap_version.empty() ? kVersion : p.agrimap_version) +
      "\n";
  if (!p.pipeline.empty()) s += "pipeline: " + one_line(p.pipeline) + "\n";
  if (!p.parameters_json.empty()) s += "parameters: " + one_line(p.parameters_json) + "\n";
  for (const auto& [path, hash] : p.input_hashes) {
    s += "input: " + one_line(path) + "=" + one_line(hash) + "\n";
  }
  return s;
}

std::string provenance_comments(const ExportProvenance& provenance, const std::string& marker) {
  const std::string lines = provenance_lines(provenance);
  std::string out;
  std::size_t start = 0;
  while (start < lines.size()) {
    const std::size_t end = lines.find('\n', start);
    out += marker + lines.substr(start, end - start) + "\n";
    start = end == std::string::npos ? lines.size() : end + 1;
  }
  return out;
}

}  // namespace agrimap::io
