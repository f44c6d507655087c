// Typed parameter declarations: the one place a pipeline's parameters are described. The GUI
// panel, CLI `--set key=value`, project files and `agrimap-cli plugins --json` read these.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "model/expected.h"
#include "model/roi.h"

namespace agrimap::pipeline {

enum class ParamType { kBool, kInt, kDouble, kEnum, kString, kRoi, kFile };

// Enum and string and file values are strings; ROI values are Roi.
using ParamValue = std::variant<bool, std::int64_t, double, std::string, Roi>;
using ParamValues = std::map<std::string, ParamValue>;  // ordered: deterministic hashing

struct ParamSpec {
  std::string key;    // snake_case, unique within a plugin
  std::string label;  // short human label (translatable in the GUI)
  ParamType type = ParamType::kDouble;
  ParamValue default_value;
  std::optional<double> min, max;    // inclusive bounds for int and double
  std::string unit;                  // "m", "s", "deg", "" ...
  std::string help;                  // one or two sentences, shown as tooltip and in docs
  std::vector<std::string> choices;  // allowed values of an enum
  std::vector<std::string> affects;  // ids of the steps that read it
  std::string file_filter;           // for files: e.g. "*.pcd *.ply"
};

// One validation finding, shown beside the widget or printed by the CLI.
struct Issue {
  std::string key;
  std::string message;
  bool operator==(const Issue& o) const { return key == o.key && message == o.message; }
};

const char* type_name(ParamType t);
Expected<ParamType> parse_type_name(const std::string& name);

// Checks the value's type, range and choices against the spec; empty when valid.
std::vector<Issue> check_value(const ParamSpec& spec, const ParamValue& value);

// Text form used by the CLI and the docs; parse_value reports malformed text as an Issue.
std::string format_value(const ParamValue& value);
Expected<ParamValue> parse_value(const ParamSpec& spec, const std::string& text);

// Canonical bytes for hashing: type tag plus exact value (doubles by bit pattern).
std::string canonical(const ParamValue& value);

}  // namespace agrimap::pipeline
