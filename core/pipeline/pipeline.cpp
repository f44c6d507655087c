#include "pipeline/pipeline.h"

#include "pipeline/suggest.h"

namespace agrimap::pipeline {
namespace {

std::vector<std::string> param_keys(const std::vector<ParamSpec>& params) {
  std::vector<std::string> keys;
  for (const auto& p : params) keys.push_back(p.key);
  return keys;
}

}  // namespace

const ParamSpec* PipelineDef::find_param(const std::string& key) const {
  for (const auto& p : params) {
    if (p.key == key) return &p;
  }
  return nullptr;
}

const StepDef* PipelineDef::find_step(const std::string& step_id) const {
  for (const auto& s : steps) {
    if (s.id == step_id) return &s;
  }
  return nullptr;
}

ParamValues PipelineDef::defaults() const {
  ParamValues v;
  for (const auto& p : params) v[p.key] = p.default_value;
  return v;
}

std::vector<Issue> PipelineDef::validate(const ParamValues& values) const {
  std::vector<Issue> issues;
  for (const auto& [key, value] : values) {
    const ParamSpec* spec = find_param(key);
    if (!spec) {
      issues.push_back({key, "unknown parameter for pipeline '" + id + "'" +
                                 did_you_mean(key, param_keys(params))});
      continue;
    }
    auto found = check_value(*spec, value);
    issues.insert(issues.end(), found.begin(), found.end());
  }
  for (const auto& p : params) {
    if (!values.count(p.key)) issues.push_back({p.key, "missing value"});
  }
  if (issues.empty() && cross_check) {
    auto found = cross_check(values);
    issues.insert(issues.end(), found.begin(), found.end());
  }
  return issues;
}

std::vector<Issue> PipelineDef::apply_overrides(const std::vector<std::string>& assignments,
                                                ParamValues& values) const {
  std::vector<Issue> issues;
  for (const auto& a : assignments) {
    const auto eq = a.find('=');
    if (eq == std::string::npos || eq == 0) {
      issues.push_back({a, "expected key=value"});
      continue;
    }
    const std::string key = a.substr(0, eq);
    const ParamSpec* spec = find_param(key);
    if (!spec) {
      issues.push_back({key, "unknown parameter for pipeline '" + id + "'" +
                                 did_you_mean(key, param_keys(params))});
      continue;
    }
    auto v = parse_value(*spec, a.substr(eq + 1));
    if (!v.ok()) {
      issues.push_back({key, v.error()});
      continue;
    }
    values[key] = *v;
  }
  return issues;
}

}  // namespace agrimap::pipeline
