#include "pipeline/param.h"

#include <gtest/gtest.h>

#include <cmath>

#include "pipeline/pipeline.h"

namespace agrimap::pipeline {
namespace {

ParamSpec double_spec() {
  ParamSpec s;
  s.key = "voxel_size";
  s.type = ParamType::kDouble;
  s.min = 0.01;
  s.max = 1.0;
  s.unit = "m";
  return s;
}

TEST(Param, RangeMessagesNameTheBoundAndUnit) {
  auto issues = check_value(double_spec(), 2.0);
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_EQ(issues[0].key, "voxel_size");
  EXPECT_EQ(issues[0].message, "must be at most 1 m");
  EXPECT_EQ(check_value(double_spec(), 0.001)[0].message, "must be at least 0.01 m");
  EXPECT_TRUE(check_value(double_spec(), 0.5).empty());
  EXPECT_EQ(check_value(double_spec(), std::nan(""))[0].message, "must be a finite number");
}

TEST(Param, ParsesEveryTypeFromText) {
  ParamSpec b{"flag", "", ParamType::kBool};
  EXPECT_EQ(std::get<bool>(*parse_value(b, "true")), true);
  EXPECT_FALSE(parse_value(b, "yes please").ok());
  ParamSpec i{"k", "", ParamType::kInt};
  EXPECT_EQ(std::get<std::int64_t>(*parse_value(i, "-42")), -42);
  EXPECT_EQ(parse_value(i, "4.2").error(), "parameter 'k': '4.2' is not an integer");
  EXPECT_DOUBLE_EQ(std::get<double>(*parse_value(double_spec(), "0.25")), 0.25);
  ParamSpec r{"roi", "", ParamType::kRoi};
  EXPECT_DOUBLE_EQ(std::get<Roi>(*parse_value(r, "0,0,0.5,1,1,1.5")).min_z, 0.5);
}

TEST(Param, FormatAndParseRoundTrip) {
  const ParamValue v = 0.1 + 0.2;  // not exactly representable in short decimal
  EXPECT_EQ(std::get<double>(*parse_value(double_spec(), format_value(v))), 0.1 + 0.2);
}

TEST(Param, CanonicalFormDistinguishesTypesAndValues) {
  EXPECT_NE(canonical(ParamValue{1.0}), canonical(ParamValue{std::int64_t{1}}));
  EXPECT_NE(canonical(ParamValue{1.0}), canonical(ParamValue{1.0000000000000002}));
  EXPECT_EQ(canonical(ParamValue{std::string("a")}), canonical(ParamValue{std::string("a")}));
}

struct Cfg {
  double a;
  bool b;
};

TEST(Param, OverridesRejectUnknownAndUnusedKeys) {
  auto table = std::make_shared<ParamTable<Cfg>>();
  table->add_double({"a", "A", {}, {}, {}, {}, "", "", {}, {"s1"}}, &Cfg::a, 1.0);
  table->add_bool({"b", "B", {}, {}, {}, {}, "", "", {}, {"other_pipelines_step"}}, &Cfg::b, false);
  PipelineBuilder<Cfg> builder("p", "P", table);
  builder.step({"s1", "S1"}, [](const Cfg&, StepIO&, Context&) { return std::string(); });
  auto def = builder.build();
  ASSERT_EQ(def->params.size(), 1u);  // `b` is read by no step of this pipeline
  ParamValues values = def->defaults();
  auto issues = def->apply_overrides({"a=2.5", "b=true", "zzz=1", "novalue"}, values);
  ASSERT_EQ(issues.size(), 3u);
  EXPECT_EQ(issues[0].key, "b");
  EXPECT_EQ(issues[1].key, "zzz");
  EXPECT_EQ(issues[2].message, "expected key=value");
  EXPECT_DOUBLE_EQ(std::get<double>(values.at("a")), 2.5);
  EXPECT_DOUBLE_EQ(table->decode(values).a, 2.5);
}

}  // namespace
}  // namespace agrimap::pipeline
