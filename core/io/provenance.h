// Where an exported file came from: written into the file itself where the format allows it
// (GeoTIFF metadata items, YAML and TUM comments), so a map found on a robot names its run.
#pragma once

#include <map>
#include <string>

namespace agrimap::io {

struct ExportProvenance {
  std::string agrimap_version;                      // e.g. "0.1.0"; empty: the library's own
  std::string pipeline;                             // pipeline id and version, "afpcp_slam@1"
  std::string parameters_json;                      // parameter values as a JSON object
  std::map<std::string, std::string> input_hashes;  // input path -> "xxh3:..." content hash
};

// The provenance as "key: value" lines (no comment marker), one line per item: the JSON is
// flattened to one line, hashes are "path=hash" pairs. Empty fields are left out.
std::string provenance_lines(const ExportProvenance& provenance);
// The same lines, each behind `marker` ("# " for YAML and TUM comments).
std::string provenance_comments(const ExportProvenance& provenance, const std::string& marker);

}  // namespace agrimap::io
