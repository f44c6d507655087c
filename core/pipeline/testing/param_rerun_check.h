// For tests of every shipped pipeline: changing any parameter must re-run exactly the steps
// that read it (ParamSpec::affects, derived from the steps' config slices) and the steps
// downstream of them (through the products they read), and nothing else. Runs the pipeline
// to the end on a small source, then once per parameter with that parameter changed to
// another valid value, and compares which steps really executed again with the steps whose
// config slice holds the parameter's members.
#pragma once

#include <algorithm>
#include <functional>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "pipeline/session.h"

namespace agrimap::pipeline::testing {

// Other valid-looking values of `spec` near `v`, most plausible first.
inline std::vector<ParamValue> other_values(const ParamSpec& spec, const ParamValue& v) {
  const double lo = spec.min.value_or(-1e300), hi = spec.max.value_or(1e300);
  std::vector<ParamValue> out;
  if (const auto* b = std::get_if<bool>(&v)) out.push_back(!*b);
  if (const auto* i = std::get_if<std::int64_t>(&v)) {
    for (std::int64_t c : {*i + 1, *i - 1, *i * 2}) {
      if (c != *i && c >= lo && c <= hi) out.push_back(c);
    }
  }
  if (const auto* d = std::get_if<double>(&v)) {
    for (double c : {*d * 1.1, *d * 0.9, *d + 0.1, *d - 0.1, (lo + hi) / 2.0}) {
      if (c != *d && c >= lo && c <= hi) out.push_back(c);
    }
  }
  if (const auto* s = std::get_if<std::string>(&v); s && spec.type == ParamType::kEnum) {
    for (const auto& c : spec.choices) {
      if (c != *s) out.push_back(c);
    }
  }
  if (const auto* s = std::get_if<std::string>(&v); s && spec.type == ParamType::kString) {
    // Free text: the empty string, a number (a list of ids), the text with one more character.
    for (std::string c : {std::string(), std::string("1"), *s + "1"}) {
      if (c != *s) out.push_back(c);
    }
  }
  if (const auto* r = std::get_if<Roi>(&v)) {
    Roi smaller = *r;
    smaller.max_x -= 0.01 * (r->max_x - r->min_x);
    out.push_back(smaller);
  }
  return out;
}

// The steps whose config slice holds a member that parameter `key` binds.
inline std::vector<std::string> steps_reading(const PipelineDef& def, const std::string& key) {
  std::vector<std::string> out;
  const auto it = def.param_members.find(key);
  if (it == def.param_members.end()) return out;
  for (const auto& step : def.steps) {
    for (const auto& m : it->second) {
      if (step.slice_size > 0 && m.offset >= step.slice_offset &&
          m.offset + m.size <= step.slice_offset + step.slice_size) {
        out.push_back(step.id);
        break;
      }
    }
  }
  return out;
}

// The steps that must re-run when the steps `changed` read a new value: those and every
// step that reads a product of a re-run step.
inline std::set<std::string> rerun_closure(const PipelineDef& def,
                                           const std::vector<std::string>& changed) {
  std::set<std::string> rerun(changed.begin(), changed.end()), dirty;
  for (const auto& step : def.steps) {
    bool reads_dirty = rerun.count(step.id) > 0;
    for (const auto& in : step.inputs) reads_dirty = reads_dirty || dirty.count(in) > 0;
    if (!reads_dirty) continue;
    rerun.insert(step.id);
    dirty.insert(step.outputs.begin(), step.outputs.end());
  }
  return rerun;
}

// One message per parameter whose change re-ran other steps than expected, or that could not
// be exercised; empty when every parameter behaves. `base` overrides defaults (a small scene).
inline std::vector<std::string> param_rerun_mismatches(
    const std::shared_ptr<const PipelineDef>& def,
    const std::function<std::shared_ptr<FrameSource>()>& source, const ParamValues& base = {}) {
  std::vector<std::string> out;
  auto executions = [](const Session& s) {
    std::vector<std::size_t> n;
    for (const auto& st : s.stats()) n.push_back(st.executions);
    return n;
  };
  for (const auto& spec : def->params) {
    const std::string where = def->id + " / " + spec.key + ": ";
    Session s(def, source());
    if (!s.set_params(base).empty()) return {def->id + ": the base values are invalid"};
    const RunOutcome first = s.run();
    if (first.state != RunState::kDone) return {def->id + ": the base run failed: " + first.error};
    const auto before = executions(s);
    bool changed = false;
    for (const auto& v : other_values(spec, s.params().at(spec.key))) {
      if (s.set_param(spec.key, v).empty()) {
        changed = true;
        break;
      }
    }
    if (!changed) {
      out.push_back(where + "no other valid value to try");
      continue;
    }
    const RunOutcome again = s.run();
    if (again.state != RunState::kDone) {
      out.push_back(where + "the run with a changed value failed: " + again.error);
      continue;
    }
    const auto after = executions(s);
    std::set<std::string> ran;
    for (std::size_t i = 0; i < after.size(); ++i) {
      if (after[i] > before[i]) ran.insert(def->steps[i].id);
    }
    const auto want = rerun_closure(*def, steps_reading(*def, spec.key));
    if (ran != want) {
      std::string got, exp;
      for (const auto& id : ran) got += " " + id;
      for (const auto& id : want) exp += " " + id;
      out.push_back(where + "re-ran {" + got + " } instead of {" + exp + " }");
    }
  }
  return out;
}

}  // namespace agrimap::pipeline::testing
