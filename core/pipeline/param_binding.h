// How a parameter reaches a nested member of a plugin's Config: a chain of member pointers,
// the conversion between the value a user sets and the value the member stores, and where the
// member lies inside Config (so that the steps reading it can be derived, pipeline.h).
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>
#include <type_traits>
#include <vector>

#include "model/roi.h"
#include "pipeline/param.h"

namespace agrimap::pipeline {

// The member reached from `object` through `path` (outermost member first); no path: itself.
template <class Object>
constexpr Object& follow(Object& object) {
  return object;
}
template <class Object, class Member>
constexpr decltype(auto) follow(Object& object, Member member) {
  return (object.*member);
}
template <class Object, class Member, class... Rest>
constexpr decltype(auto) follow(Object& object, Member member, Rest... rest) {
  return follow(object.*member, rest...);
}

// Bytes [offset, offset + size) of a member inside its outermost struct.
struct MemberRange {
  std::size_t offset = 0;
  std::size_t size = 0;
  bool inside(const MemberRange& outer) const {
    return offset >= outer.offset && offset + size <= outer.offset + outer.size;
  }
};

template <class Config, class... Path>
MemberRange member_range(Path... path) {
  static const Config probe{};
  const auto& member = follow(probe, path...);
  const auto* base = reinterpret_cast<const unsigned char*>(&probe);
  const auto* at = reinterpret_cast<const unsigned char*>(&member);
  return {static_cast<std::size_t>(at - base), sizeof(member)};
}

// Set value -> stored value: floating point members store value * factor; enum members store
// the index of the choice.
struct ValueConversion {
  double factor = 1.0;
  std::vector<std::string> choices;
};

// A stored value shown in the set unit: value / factor, rounded to 12 significant digits so
// that 20 deg stored as 20 * pi / 180 rad reads 20 again.
inline double shown_value(double stored, double factor) {
  if (factor == 1.0) return stored;
  char text[32];
  std::snprintf(text, sizeof text, "%.12g", stored / factor);
  return std::strtod(text, nullptr);
}

template <class Config>
struct Binding {
  ParamType type = ParamType::kDouble;
  bool is_enum = false;  // a C++ enum member
  MemberRange range;
  std::function<void(Config&, const ParamValue&, const ValueConversion&)> set;
  std::function<ParamValue(const Config&, const ValueConversion&)> get;
};

template <class Config, class... Path>
Binding<Config> make_binding(Path... path) {
  using Member =
      std::remove_cv_t<std::remove_reference_t<decltype(follow(std::declval<Config&>(), path...))>>;
  Binding<Config> b;
  b.range = member_range<Config>(path...);
  if constexpr (std::is_same_v<Member, bool>) {
    b.type = ParamType::kBool;
    b.set = [=](Config& c, const ParamValue& v, const ValueConversion&) {
      follow(c, path...) = std::get<bool>(v);
    };
    b.get = [=](const Config& c, const ValueConversion&) -> ParamValue {
      return follow(c, path...);
    };
  } else if constexpr (std::is_enum_v<Member>) {
    b.type = ParamType::kEnum;
    b.is_enum = true;
    b.set = [=](Config& c, const ParamValue& v, const ValueConversion& conv) {
      const auto& s = std::get<std::string>(v);
      for (std::size_t i = 0; i < conv.choices.size(); ++i) {
        if (conv.choices[i] == s) follow(c, path...) = static_cast<Member>(i);
      }
    };
    b.get = [=](const Config& c, const ValueConversion& conv) -> ParamValue {
      const auto i = static_cast<std::size_t>(follow(c, path...));
      return i < conv.choices.size() ? conv.choices[i] : std::string();
    };
  } else if constexpr (std::is_integral_v<Member>) {
    b.type = ParamType::kInt;
    b.set = [=](Config& c, const ParamValue& v, const ValueConversion&) {
      follow(c, path...) = static_cast<Member>(std::get<std::int64_t>(v));
    };
    b.get = [=](const Config& c, const ValueConversion&) -> ParamValue {
      return static_cast<std::int64_t>(follow(c, path...));
    };
  } else if constexpr (std::is_floating_point_v<Member>) {
    b.type = ParamType::kDouble;
    b.set = [=](Config& c, const ParamValue& v, const ValueConversion& conv) {
      follow(c, path...) = static_cast<Member>(std::get<double>(v) * conv.factor);
    };
    b.get = [=](const Config& c, const ValueConversion& conv) -> ParamValue {
      return shown_value(static_cast<double>(follow(c, path...)), conv.factor);
    };
  } else if constexpr (std::is_same_v<Member, std::string>) {
    b.type = ParamType::kString;  // kEnum with choices, kFile with file(): ParamTable decides
    b.set = [=](Config& c, const ParamValue& v, const ValueConversion&) {
      follow(c, path...) = std::get<std::string>(v);
    };
    b.get = [=](const Config& c, const ValueConversion&) -> ParamValue {
      return follow(c, path...);
    };
  } else {
    static_assert(std::is_same_v<Member, Roi>,
                  "a parameter binds bool, int, double, string, "
                  "enum or Roi members");
    b.type = ParamType::kRoi;
    b.set = [=](Config& c, const ParamValue& v, const ValueConversion&) {
      follow(c, path...) = std::get<Roi>(v);
    };
    b.get = [=](const Config& c, const ValueConversion&) -> ParamValue {
      return follow(c, path...);
    };
  }
  return b;
}

}  // namespace agrimap::pipeline
