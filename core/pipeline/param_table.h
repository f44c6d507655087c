// Binds a table of ParamSpecs to a plain config struct, so algorithm code reads
// `config.voxel_size` while the table stays the single declaration of every parameter.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "pipeline/param.h"

namespace agrimap::pipeline {

template <class Config>
class ParamTable {
 public:
  // Cross-field checks on a decoded config (e.g. min_height < max_height).
  using Check = std::function<std::vector<Issue>(const Config&)>;

  ParamTable& add_bool(ParamSpec spec, bool Config::*field, bool def) {
    spec.type = ParamType::kBool;
    spec.default_value = def;
    return bind(std::move(spec), field);
  }
  ParamTable& add_int(ParamSpec spec, int Config::*field, int def) {
    spec.type = ParamType::kInt;
    spec.default_value = static_cast<std::int64_t>(def);
    entries_.push_back({spec, [field](Config& c, const ParamValue& v) {
                          c.*field = static_cast<int>(std::get<std::int64_t>(v));
                        }});
    return *this;
  }
  ParamTable& add_double(ParamSpec spec, double Config::*field, double def) {
    spec.type = ParamType::kDouble;
    spec.default_value = def;
    return bind(std::move(spec), field);
  }
  ParamTable& add_enum(ParamSpec spec, std::string Config::*field, std::string def,
                       std::vector<std::string> choices) {
    spec.type = ParamType::kEnum;
    spec.default_value = std::move(def);
    spec.choices = std::move(choices);
    return bind(std::move(spec), field);
  }
  ParamTable& add_string(ParamSpec spec, std::string Config::*field, std::string def,
                         ParamType type = ParamType::kString) {
    spec.type = type;
    spec.default_value = std::move(def);
    return bind(std::move(spec), field);
  }
  ParamTable& add_file(ParamSpec spec, std::string Config::*field, std::string def) {
    return add_string(std::move(spec), field, std::move(def), ParamType::kFile);
  }
  ParamTable& add_roi(ParamSpec spec, Roi Config::*field, Roi def) {
    spec.type = ParamType::kRoi;
    spec.default_value = def;
    return bind(std::move(spec), field);
  }
  ParamTable& check(Check c) {
    checks_.push_back(std::move(c));
    return *this;
  }

  std::vector<ParamSpec> specs() const {
    std::vector<ParamSpec> out;
    for (const auto& e : entries_) out.push_back(e.spec);
    return out;
  }

  // Decodes complete, type-checked values into the struct; keys missing from `values` keep
  // their defaults.
  Config decode(const ParamValues& values) const {
    Config c{};
    for (const auto& e : entries_) {
      auto it = values.find(e.spec.key);
      e.assign(c, it == values.end() ? e.spec.default_value : it->second);
    }
    return c;
  }

  std::vector<Issue> cross_check(const ParamValues& values) const {
    std::vector<Issue> out;
    const Config c = decode(values);
    for (const auto& chk : checks_) {
      auto found = chk(c);
      out.insert(out.end(), found.begin(), found.end());
    }
    return out;
  }

 private:
  template <class T>
  ParamTable& bind(ParamSpec spec, T Config::*field) {
    entries_.push_back(
        {std::move(spec), [field](Config& c, const ParamValue& v) { c.*field = std::get<T>(v); }});
    return *this;
  }
  struct Entry {
    ParamSpec spec;
    std::function<void(Config&, const ParamValue&)> assign;
  };
  std::vector<Entry> entries_;
  std::vector<Check> checks_;
};

}  // namespace agrimap::pipeline
