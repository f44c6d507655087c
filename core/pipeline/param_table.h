// Binds a table of parameter declarations to the option structs the algorithms read, so that
// a plugin's Config is made of those structs (`{RoiOptions roi; LocalSlamOptions local; ...}`)
// and every default exists once: in the option struct's member initialiser. A declaration
// names its key, label, range, unit and help, and binds one or more nested members:
//
//   t.param("csm_angular_window", "CSM angular window")
//       .range(0.0, 180.0).degrees()  // shown and set in deg, stored in rad
//       .help("Half size of the correlative search in yaw.")
//       .bind(&Config::local, &LocalSlamOptions::correlative, &CorrelativeOptions::angular_window);
//
// The parameter's type follows from the member's type (bool, integer, floating point,
// std::string, an enum with `choices`, Roi). Which steps read a parameter is not typed: a step
// receives one slice of the Config (PipelineBuilder::step), and the parameter affects the steps
// whose slice holds one of its bound members (param_binding.h).
#pragma once

#include <deque>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "pipeline/param.h"
#include "pipeline/param_binding.h"

namespace agrimap::pipeline {

template <class Config>
class ParamTable;

// One parameter's declaration, filled by named setters.
template <class Config>
class ParamDecl {
 public:
  ParamDecl(std::string key, std::string label) : conv_{} {
    spec_.key = std::move(key);
    spec_.label = std::move(label);
  }
  ParamDecl& range(double lo, double hi) {
    spec_.min = lo;
    spec_.max = hi;
    return *this;
  }
  ParamDecl& min(double lo) {
    spec_.min = lo;
    return *this;
  }
  ParamDecl& unit(std::string u) {
    spec_.unit = std::move(u);
    return *this;
  }
  // Shown and set in `unit`, stored as value * factor (e.g. deg -> rad).
  ParamDecl& stored_as(std::string u, double factor) {
    spec_.unit = std::move(u);
    conv_.factor = factor;
    return *this;
  }
  ParamDecl& degrees() { return stored_as("deg", 3.14159265358979323846 / 180.0); }
  ParamDecl& help(std::string h) {
    spec_.help = std::move(h);
    return *this;
  }
  // The allowed values of an enum: a std::string member holds the choice, an enum member the
  // choice's index in this list.
  ParamDecl& choices(std::vector<std::string> c) {
    conv_.choices = std::move(c);
    return *this;
  }
  // A std::string member that names a file; `filter` such as "*.pcd *.ply".
  ParamDecl& file(std::string filter) {
    is_file_ = true;
    spec_.file_filter = std::move(filter);
    return *this;
  }
  // Binds the member reached from Config by `path` (member pointers, outermost first). A key
  // may bind several members (e.g. a range limit that two stages read); they get one value.
  template <class... Path>
  ParamDecl& bind(Path... path) {
    bindings_.push_back(make_binding<Config>(path...));
    return *this;
  }

 private:
  friend class ParamTable<Config>;
  ParamSpec spec_;
  ValueConversion conv_;
  bool is_file_ = false;
  std::vector<Binding<Config>> bindings_;
};

template <class Config>
class ParamTable {
 public:
  // Cross-field checks on a decoded config (e.g. min_height < max_height).
  using Check = std::function<std::vector<Issue>(const Config&)>;

  // `defaults`: the config whose members give every parameter's default (a variant of a
  // method may start from other defaults than the option structs' own).
  explicit ParamTable(Config defaults = Config{}) : defaults_(std::move(defaults)) {}

  ParamDecl<Config>& param(std::string key, std::string label) {
    return decls_.emplace_back(std::move(key), std::move(label));
  }
  ParamTable& check(Check c) {
    checks_.push_back(std::move(c));
    return *this;
  }

  // The specs with type and default filled; `affects` is left to the pipeline.
  std::vector<ParamSpec> specs() const {
    std::vector<ParamSpec> out;
    for (const auto& d : decls_) {
      ParamSpec s = d.spec_;
      s.choices = d.conv_.choices;
      if (!d.bindings_.empty()) {
        const Binding<Config>& b = d.bindings_.front();
        s.type = b.type;
        if (b.type == ParamType::kString && d.is_file_) s.type = ParamType::kFile;
        if (b.type == ParamType::kString && !s.choices.empty()) s.type = ParamType::kEnum;
        s.default_value = b.get(defaults_, d.conv_);
      }
      out.push_back(std::move(s));
    }
    return out;
  }

  // Mistakes in the declarations (no binding, a duplicate key, bound members whose defaults
  // disagree, an enum without choices), one message each; a test asserts there are none.
  std::vector<std::string> declaration_errors() const {
    std::vector<std::string> out;
    for (std::size_t i = 0; i < decls_.size(); ++i) {
      const auto& d = decls_[i];
      const std::string key = "parameter '" + d.spec_.key + "': ";
      for (std::size_t j = 0; j < i; ++j) {
        if (decls_[j].spec_.key == d.spec_.key) out.push_back(key + "declared twice");
      }
      if (d.bindings_.empty()) out.push_back(key + "binds no member");
      for (const auto& b : d.bindings_) {
        if (b.type != d.bindings_.front().type) out.push_back(key + "bound members differ in type");
        if (!(b.get(defaults_, d.conv_) == d.bindings_.front().get(defaults_, d.conv_))) {
          out.push_back(key + "bound members have different defaults");
        }
        if (b.is_enum && d.conv_.choices.empty()) out.push_back(key + "enum without choices");
      }
    }
    return out;
  }

  // For every parameter (in declaration order), the [offset, offset + size) byte ranges of the
  // members it binds inside Config.
  std::vector<std::vector<MemberRange>> member_ranges() const {
    std::vector<std::vector<MemberRange>> out;
    for (const auto& d : decls_) {
      std::vector<MemberRange> r;
      for (const auto& b : d.bindings_) r.push_back(b.range);
      out.push_back(std::move(r));
    }
    return out;
  }

  // Decodes complete, type-checked values into the struct; keys missing from `values` keep
  // their defaults.
  Config decode(const ParamValues& values) const {
    Config c = defaults_;
    for (const auto& d : decls_) {
      auto it = values.find(d.spec_.key);
      if (it == values.end()) continue;
      for (const auto& b : d.bindings_) b.set(c, it->second, d.conv_);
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
  Config defaults_;
  std::deque<ParamDecl<Config>> decls_;  // deque: references from param() stay valid
  std::vector<Check> checks_;
};

}  // namespace agrimap::pipeline
