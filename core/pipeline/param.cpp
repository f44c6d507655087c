#include "pipeline/param.h"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <sstream>

namespace agrimap::pipeline {
namespace {

bool matches_type(ParamType t, const ParamValue& v) {
  switch (t) {
    case ParamType::kBool:
      return std::holds_alternative<bool>(v);
    case ParamType::kInt:
      return std::holds_alternative<std::int64_t>(v);
    case ParamType::kDouble:
      return std::holds_alternative<double>(v);
    case ParamType::kEnum:
    case ParamType::kString:
    case ParamType::kFile:
      return std::holds_alternative<std::string>(v);
    case ParamType::kRoi:
      return std::holds_alternative<Roi>(v);
  }
  return false;
}

std::string bound_text(double d) {
  std::ostringstream s;
  s << d;
  return s.str();
}

}  // namespace

const char* type_name(ParamType t) {
  switch (t) {
    case ParamType::kBool:
      return "bool";
    case ParamType::kInt:
      return "int";
    case ParamType::kDouble:
      return "double";
    case ParamType::kEnum:
      return "enum";
    case ParamType::kString:
      return "string";
    case ParamType::kRoi:
      return "roi";
    case ParamType::kFile:
      return "file";
  }
  return "?";
}

Expected<ParamType> parse_type_name(const std::string& name) {
  for (ParamType t : {ParamType::kBool, ParamType::kInt, ParamType::kDouble, ParamType::kEnum,
                      ParamType::kString, ParamType::kRoi, ParamType::kFile}) {
    if (name == type_name(t)) return t;
  }
  return Error{"unknown parameter type '" + name + "'"};
}

std::vector<Issue> check_value(const ParamSpec& spec, const ParamValue& value) {
  if (!matches_type(spec.type, value)) {
    return {{spec.key, std::string("expected a value of type ") + type_name(spec.type)}};
  }
  std::vector<Issue> issues;
  auto check_range = [&](double d) {
    if (!std::isfinite(d)) {
      issues.push_back({spec.key, "must be a finite number"});
      return;
    }
    if (spec.min && d < *spec.min) {
      issues.push_back({spec.key, "must be at least " + bound_text(*spec.min) +
                                      (spec.unit.empty() ? "" : " " + spec.unit)});
    }
    if (spec.max && d > *spec.max) {
      issues.push_back({spec.key, "must be at most " + bound_text(*spec.max) +
                                      (spec.unit.empty() ? "" : " " + spec.unit)});
    }
  };
  switch (spec.type) {
    case ParamType::kInt:
      check_range(static_cast<double>(std::get<std::int64_t>(value)));
      break;
    case ParamType::kDouble:
      check_range(std::get<double>(value));
      break;
    case ParamType::kEnum: {
      const auto& s = std::get<std::string>(value);
      bool found = false;
      for (const auto& c : spec.choices) found = found || c == s;
      if (!found) {
        std::string all;
        for (const auto& c : spec.choices) all += (all.empty() ? "" : ", ") + c;
        issues.push_back({spec.key, "'" + s + "' is not one of: " + all});
      }
      break;
    }
    case ParamType::kRoi: {
      const std::string why = check_roi(std::get<Roi>(value));
      if (!why.empty()) issues.push_back({spec.key, why});
      break;
    }
    default:
      break;
  }
  return issues;
}

std::string format_value(const ParamValue& value) {
  struct Visitor {
    std::string operator()(bool b) const { return b ? "true" : "false"; }
    std::string operator()(std::int64_t i) const { return std::to_string(i); }
    std::string operator()(double d) const {
      std::ostringstream s;
      s.precision(17);
      s << d;
      return s.str();
    }
    std::string operator()(const std::string& s) const { return s; }
    std::string operator()(const Roi& r) const { return to_string(r); }
  };
  return std::visit(Visitor{}, value);
}

Expected<ParamValue> parse_value(const ParamSpec& spec, const std::string& text) {
  const std::string where = "parameter '" + spec.key + "': ";
  switch (spec.type) {
    case ParamType::kBool:
      if (text == "true" || text == "1" || text == "on") return ParamValue{true};
      if (text == "false" || text == "0" || text == "off") return ParamValue{false};
      return Error{where + "'" + text + "' is not a bool (true/false)"};
    case ParamType::kInt: {
      char* end = nullptr;
      errno = 0;
      const long long v = std::strtoll(text.c_str(), &end, 10);
      if (text.empty() || *end != '\0' || errno == ERANGE) {
        return Error{where + "'" + text + "' is not an integer"};
      }
      return ParamValue{static_cast<std::int64_t>(v)};
    }
    case ParamType::kDouble: {
      char* end = nullptr;
      const double v = std::strtod(text.c_str(), &end);
      if (text.empty() || *end != '\0') return Error{where + "'" + text + "' is not a number"};
      return ParamValue{v};
    }
    case ParamType::kRoi: {
      auto roi = parse_roi(text);
      if (!roi.ok()) return Error{where + roi.error()};
      return ParamValue{*roi};
    }
    default:
      return ParamValue{text};
  }
}

std::string canonical(const ParamValue& value) {
  std::string out(1, static_cast<char>('0' + value.index()));
  if (const auto* d = std::get_if<double>(&value)) {
    char bytes[sizeof(double)];
    std::memcpy(bytes, d, sizeof(double));
    out.append(bytes, sizeof(double));
    return out;
  }
  return out + format_value(value);
}

}  // namespace agrimap::pipeline
