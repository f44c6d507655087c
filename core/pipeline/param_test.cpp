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
  struct A {
    double a = 1.0;
  } one;
  struct B {
    bool b = false;
  } two;
};

TEST(Param, OverridesRejectUnknownAndUnusedKeys) {
  auto table = std::make_shared<ParamTable<Cfg>>();
  table->param("a", "A").bind(&Cfg::one, &Cfg::A::a);
  table->param("b", "B").bind(&Cfg::two, &Cfg::B::b);
  PipelineBuilder<Cfg> builder("p", "P", table);
  builder.step(
      StepDef::per_frame("s1", "S1"), [](const Cfg::A&, StepIO&, Context&) { return Status(); },
      &Cfg::one);
  auto def = builder.build();
  ASSERT_EQ(def->params.size(), 1u);  // `b` is read by no step of this pipeline
  ParamValues values = def->defaults();
  auto issues = def->apply_overrides({"a=2.5", "b=true", "zzz=1", "novalue"}, values);
  ASSERT_EQ(issues.size(), 3u);
  EXPECT_EQ(issues[0].key, "b");
  EXPECT_EQ(issues[1].key, "zzz");
  EXPECT_EQ(issues[2].message, "expected key=value");
  EXPECT_DOUBLE_EQ(std::get<double>(values.at("a")), 2.5);
  EXPECT_DOUBLE_EQ(table->decode(values).one.a, 2.5);
}

// A config made of two stages' option structs, one nested a level deeper.
enum class Score { kProbability, kLikelihood };
struct Window {
  double linear = 0.1;                   // [m]
  double angular = 20.0 * M_PI / 180.0;  // [rad]
};
struct Local {
  double range_max = 15.0;  // [m]
  Window window;
  Score score = Score::kProbability;
};
struct Filter {
  double range_max = 15.0;  // [m]
  int bins = 1800;
};
struct Nested {
  Filter filter;
  Local local;
};

std::shared_ptr<const PipelineDef> nested_pipeline(std::shared_ptr<ParamTable<Nested>> t) {
  PipelineBuilder<Nested> b("n", "N", t);
  auto nothing = [](const auto&, StepIO&, Context&) { return Status(); };
  b.step(StepDef::per_frame("filter", "Filter"), nothing, &Nested::filter);
  b.step(StepDef::per_frame("local", "Local"), nothing, &Nested::local);
  b.step(StepDef::batch("window_only", "Window"), nothing, &Nested::local, &Local::window);
  return b.build();
}

std::shared_ptr<ParamTable<Nested>> nested_table() {
  auto t = std::make_shared<ParamTable<Nested>>();
  t->param("range_max", "Range")
      .range(0.1, 100)
      .unit("m")
      .bind(&Nested::filter, &Filter::range_max)
      .bind(&Nested::local, &Local::range_max);
  t->param("bins", "Bins").range(90, 14400).bind(&Nested::filter, &Filter::bins);
  t->param("angular", "Angular")
      .range(0, 180)
      .degrees()
      .bind(&Nested::local, &Local::window, &Window::angular);
  t->param("score", "Score")
      .choices({"probability", "likelihood"})
      .bind(&Nested::local, &Local::score);
  return t;
}

TEST(ParamTable, StepsReadTheParametersBoundInsideTheirSlice) {
  auto def = nested_pipeline(nested_table());
  ASSERT_TRUE(def->declaration_errors.empty());
  using V = std::vector<std::string>;
  EXPECT_EQ(def->find_param("range_max")->affects, (V{"filter", "local"}));
  EXPECT_EQ(def->find_param("bins")->affects, (V{"filter"}));
  EXPECT_EQ(def->find_param("angular")->affects, (V{"local", "window_only"}));
  EXPECT_EQ(def->find_param("score")->affects, (V{"local"}));
}

TEST(ParamTable, TypesDefaultsAndUnitsComeFromTheMembers) {
  auto t = nested_table();
  auto def = nested_pipeline(t);
  const ParamSpec& angular = *def->find_param("angular");
  EXPECT_EQ(angular.type, ParamType::kDouble);
  EXPECT_EQ(angular.unit, "deg");
  EXPECT_EQ(std::get<double>(angular.default_value), 20.0);  // exactly: shown in deg
  EXPECT_EQ(def->find_param("bins")->type, ParamType::kInt);
  EXPECT_EQ(std::get<std::int64_t>(def->find_param("bins")->default_value), 1800);
  EXPECT_EQ(def->find_param("score")->type, ParamType::kEnum);
  EXPECT_EQ(std::get<std::string>(def->find_param("score")->default_value), "probability");

  ParamValues v = def->defaults();
  EXPECT_EQ(t->decode(v).local.window.angular, 20.0 * M_PI / 180.0);
  v["angular"] = 90.0;
  v["score"] = std::string("likelihood");
  v["range_max"] = 4.0;
  const Nested c = t->decode(v);
  EXPECT_DOUBLE_EQ(c.local.window.angular, M_PI / 2.0);
  EXPECT_EQ(c.local.score, Score::kLikelihood);
  EXPECT_EQ(c.filter.range_max, 4.0);  // one key, both members
  EXPECT_EQ(c.local.range_max, 4.0);
}

TEST(ParamTable, DeclarationMistakesAreReported) {
  Nested defaults;
  defaults.local.range_max = 20.0;  // disagrees with filter.range_max
  auto t = std::make_shared<ParamTable<Nested>>(defaults);
  t->param("range_max", "Range")
      .bind(&Nested::filter, &Filter::range_max)
      .bind(&Nested::local, &Local::range_max);
  t->param("bins", "Bins");
  t->param("bins", "Bins").bind(&Nested::filter, &Filter::bins);
  t->param("score", "Score").bind(&Nested::local, &Local::score);
  const std::vector<std::string> want{
      "parameter 'range_max': bound members have different defaults",
      "parameter 'bins': binds no member", "parameter 'bins': declared twice",
      "parameter 'score': enum without choices"};
  EXPECT_EQ(t->declaration_errors(), want);
}

}  // namespace
}  // namespace agrimap::pipeline
