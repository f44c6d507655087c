#include "pipeline/session.h"

#include <gtest/gtest.h>

#include <thread>

#include "pipeline/testing/param_rerun_check.h"

namespace agrimap::pipeline {
namespace {

// A four-step test pipeline: scale (reads `gain`) -> offset (reads `offset`) -> sum (stateful
// accumulator, reads nothing) -> total (batch, reads `label`).
struct Config {
  struct Scale {
    double gain = 2.0;
    int fail_at_frame = -1;
  } scale;
  struct Offset {
    double offset = 1.0;  // [m]
  } offset;
  struct Total {
    std::string label = "a";
  } total;
};

std::shared_ptr<const PipelineDef> make_pipeline() {
  auto table = std::make_shared<ParamTable<Config>>();
  table->param("gain", "Gain")
      .range(0.0, 10.0)
      .help("multiplier")
      .bind(&Config::scale, &Config::Scale::gain);
  table->param("offset", "Offset")
      .unit("m")
      .help("added")
      .bind(&Config::offset, &Config::Offset::offset);
  table->param("label", "Label").choices({"a", "b"}).bind(&Config::total, &Config::Total::label);
  table->param("fail_at_frame", "Fail")
      .range(-1, 1000)
      .bind(&Config::scale, &Config::Scale::fail_at_frame);
  table->check([](const Config& c) -> std::vector<Issue> {
    if (c.scale.gain == 0.0 && c.offset.offset == 0.0) {
      return {{"offset", "gain and offset cannot both be 0"}};
    }
    return {};
  });
  PipelineBuilder<Config> b("test", "Test", table);
  b.input(InputSpec::stream("value", "Number"));
  b.step(
      StepDef::per_frame("scale", "Scale").reads({"value"}).writes({"scaled"}),
      [](const Config::Scale& c, StepIO& io, Context&) -> Status {
        if (static_cast<int>(io.frame()) == c.fail_at_frame) throw std::runtime_error("boom");
        io.output("scaled", io.require<double>("value") * c.gain);
        return {};
      },
      &Config::scale);
  b.step(
      StepDef::per_frame("offset", "Offset").reads({"scaled"}).writes({"shifted"}),
      [](const Config::Offset& c, StepIO& io, Context&) -> Status {
        io.output("shifted", io.require<double>("scaled") + c.offset);
        return {};
      },
      &Config::offset);
  b.step_without_params(
      StepDef::per_frame("sum", "Sum").reads({"shifted"}).writes({"sum"}).keeps_state(),
      [](StepIO& io, Context&) -> Status {
        const double* prev = io.state<double>("sum");
        io.output("sum", (prev ? *prev : 0.0) + io.require<double>("shifted"));
        return {};
      });
  b.step(
      StepDef::batch("total", "Total").reads({"sum", "bonus"}).writes({"total"}),
      [](const Config::Total& c, StepIO& io, Context&) -> Status {
        const double* bonus = io.input<double>("bonus");  // Session::set_input's, optional
        io.output("total",
                  c.label + ":" + std::to_string(io.require<double>("sum") + (bonus ? *bonus : 0)));
        return {};
      },
      &Config::total);
  return b.build();
}

std::shared_ptr<MemoryFrameSource> make_source(int n) {
  std::vector<MemoryFrameSource::Frame> frames;
  for (int i = 0; i < n; ++i) {
    frames.push_back({0.1 * i, {{"value", Product::make(static_cast<double>(i), 0)}}});
  }
  return std::make_shared<MemoryFrameSource>(std::move(frames));
}

std::size_t execs(const Session& s, const std::string& id) {
  for (const auto& st : s.stats()) {
    if (st.id == id) return st.executions;
  }
  return 0;
}

TEST(Session, RunsAllFramesThenBatchSteps) {
  Session s(make_pipeline(), make_source(4));
  EXPECT_EQ(s.run().state, RunState::kDone);
  // sum over i of (2 i + 1) for i = 0..3 = 16
  EXPECT_DOUBLE_EQ(*s.products().at("sum").get<double>(), 16.0);
  EXPECT_EQ(*s.products().at("total").get<std::string>(), "a:16.000000");
  EXPECT_EQ(execs(s, "scale"), 4u);
  EXPECT_EQ(execs(s, "total"), 1u);
}

TEST(Session, StepAdvancesOneFrameThenOneBatchStep) {
  Session s(make_pipeline(), make_source(2));
  EXPECT_EQ(s.step().state, RunState::kIdle);
  EXPECT_EQ(s.frames_done(), 1u);
  EXPECT_EQ(s.step().state, RunState::kIdle);
  EXPECT_EQ(s.products().count("total"), 0u);
  EXPECT_EQ(s.step().state, RunState::kDone);
  EXPECT_EQ(s.products().count("total"), 1u);
}

TEST(Session, ParameterChangeRerunsOnlyReadersAndLaterSteps) {
  Session s(make_pipeline(), make_source(5));
  ASSERT_EQ(s.run().state, RunState::kDone);
  ASSERT_TRUE(s.set_param("offset", 3.0).empty());
  EXPECT_EQ(s.frames_done(), 0u);
  ASSERT_EQ(s.rerun().state, RunState::kDone);
  EXPECT_EQ(execs(s, "scale"), 5u);  // does not read offset: all cache hits
  EXPECT_EQ(execs(s, "offset"), 10u);
  EXPECT_EQ(execs(s, "sum"), 10u);
  EXPECT_EQ(execs(s, "total"), 2u);
  // sum over i of (2 i + 3) for i = 0..4 = 35
  EXPECT_DOUBLE_EQ(*s.products().at("sum").get<double>(), 35.0);

  // A batch-only parameter re-runs only the batch step.
  ASSERT_TRUE(s.set_param("label", std::string("b")).empty());
  ASSERT_EQ(s.rerun().state, RunState::kDone);
  EXPECT_EQ(execs(s, "offset"), 10u);
  EXPECT_EQ(execs(s, "total"), 3u);
  EXPECT_EQ(*s.products().at("total").get<std::string>(), "b:35.000000");

  // Going back to the old value is served from the cache.
  ASSERT_TRUE(s.set_param("offset", 1.0).empty());
  ASSERT_EQ(s.rerun().state, RunState::kDone);
  EXPECT_EQ(execs(s, "offset"), 10u);
  EXPECT_DOUBLE_EQ(*s.products().at("sum").get<double>(), 25.0);
}

TEST(Session, WithoutFrameCachingOnlyBatchOutputsAreKept) {
  SessionOptions one_pass;
  one_pass.cache_frames = false;
  Session s(make_pipeline(), make_source(5), one_pass);
  ASSERT_EQ(s.run().state, RunState::kDone);
  EXPECT_DOUBLE_EQ(*s.products().at("sum").get<double>(), 25.0);
  EXPECT_EQ(s.cache().size(), 1u);  // the batch step "total" only
  // Still correct when frames are revisited, just computed again.
  ASSERT_TRUE(s.set_param("offset", 3.0).empty());
  ASSERT_EQ(s.rerun().state, RunState::kDone);
  EXPECT_EQ(execs(s, "scale"), 10u);
  EXPECT_DOUBLE_EQ(*s.products().at("sum").get<double>(), 35.0);
  for (const auto& st : s.stats()) EXPECT_EQ(st.cache_hits, 0u) << st.id;
}

TEST(Session, SettingTheCurrentValueRerunsNothing) {
  Session s(make_pipeline(), make_source(3));
  ASSERT_EQ(s.run().state, RunState::kDone);
  ASSERT_TRUE(s.set_param("gain", 2.0).empty());
  EXPECT_TRUE(s.finished());  // nothing was invalidated
  EXPECT_EQ(s.rerun().state, RunState::kIdle);
  for (const auto& st : s.stats()) EXPECT_EQ(st.cache_hits, 0u) << st.id;
}

TEST(Session, RerunResumesWhereTheChangeFoundIt) {
  Session s(make_pipeline(), make_source(10));
  ASSERT_EQ(s.run_frames(4).state, RunState::kIdle);
  ASSERT_TRUE(s.set_param("gain", 3.0).empty());
  s.rerun();
  EXPECT_EQ(s.frames_done(), 4u);
  EXPECT_EQ(execs(s, "scale"), 8u);
}

TEST(Session, ASetInputReachesItsReaderAndAChangedOneRerunsOnlyThem) {
  Session s(make_pipeline(), make_source(3));
  ASSERT_EQ(s.run().state, RunState::kDone);
  EXPECT_EQ(*s.products().at("total").get<std::string>(), "a:9.000000");  // (0+1) + (2+1) + (4+1)
  s.set_input("bonus", Product::make(100.0, 7));
  EXPECT_EQ(s.frames_done(), 0u);
  ASSERT_EQ(s.rerun().state, RunState::kDone);
  EXPECT_EQ(*s.products().at("total").get<std::string>(), "a:109.000000");
  EXPECT_EQ(execs(s, "scale"), 3u);  // the frames came from the cache
  EXPECT_EQ(execs(s, "total"), 2u);
  s.set_input("bonus", Product::make(100.0, 7));  // the same key: nothing to do
  EXPECT_TRUE(s.finished());
  s.set_input("bonus", Product{});  // removed: the first result again, from the cache
  ASSERT_EQ(s.rerun().state, RunState::kDone);
  EXPECT_EQ(*s.products().at("total").get<std::string>(), "a:9.000000");
  EXPECT_EQ(execs(s, "total"), 2u);
}

TEST(Session, InvalidValuesAreRejectedWithMessages) {
  Session s(make_pipeline(), make_source(1));
  auto issues = s.set_param("gain", 11.0);
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_EQ(issues[0].key, "gain");
  EXPECT_EQ(issues[0].message, "must be at most 10");
  issues = s.set_param("gain", std::string("x"));
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_EQ(issues[0].message, "expected a value of type double");
  issues = s.set_param("label", std::string("c"));
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_EQ(issues[0].message, "'c' is not one of: a, b");
  issues = s.set_param("nope", 1.0);
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_EQ(issues[0].key, "nope");
  EXPECT_NE(issues[0].message.find("unknown parameter"), std::string::npos);
  issues = s.set_params({{"gain", 0.0}, {"offset", 0.0}});
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_EQ(issues[0].message, "gain and offset cannot both be 0");
  EXPECT_DOUBLE_EQ(std::get<double>(s.params().at("gain")), 2.0);  // nothing changed
}

TEST(Session, CancelStopsWithinOneFrame) {
  Session s(make_pipeline(), make_source(100));
  s.context().set_progress_callback([&](double, const std::string&) {
    if (s.frames_done() == 5) s.cancel();
  });
  EXPECT_EQ(s.run().state, RunState::kCancelled);
  EXPECT_EQ(s.frames_done(), 5u);
  s.context().set_progress_callback(nullptr);
  EXPECT_EQ(s.run().state, RunState::kDone);  // cancel is cleared once honoured
  EXPECT_EQ(s.frames_done(), 100u);
}

TEST(Session, CancelFromAnotherThreadInterruptsALongStep) {
  auto table = std::make_shared<ParamTable<Config>>();
  PipelineBuilder<Config> b("slow", "Slow", table);
  b.input(InputSpec::stream("value", "Number"));
  b.step_without_params(StepDef::per_frame("spin", "Spin").reads({"value"}).writes({"out"}),
                        [](StepIO& io, Context& ctx) -> Status {
                          while (!ctx.cancelled()) {
                            std::this_thread::sleep_for(std::chrono::milliseconds(1));
                          }
                          io.output("out", 1);
                          return {};
                        });
  Session s(b.build(), make_source(3));
  std::thread t([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(30));
    s.cancel();
  });
  EXPECT_EQ(s.run().state, RunState::kCancelled);
  t.join();
  EXPECT_EQ(s.frames_done(), 0u);
  EXPECT_EQ(s.cache().size(), 0u);  // a cancelled result is never cached
}

TEST(Session, PauseStopsAfterTheCurrentFrame) {
  Session s(make_pipeline(), make_source(20));
  s.context().set_progress_callback([&](double, const std::string&) {
    if (s.frames_done() == 7) s.pause();
  });
  EXPECT_EQ(s.run().state, RunState::kPaused);
  EXPECT_EQ(s.frames_done(), 7u);
}

TEST(Session, RunToStopsAtTheStamp) {
  Session s(make_pipeline(), make_source(20));
  EXPECT_EQ(s.run_to(0.45).state, RunState::kIdle);
  EXPECT_EQ(s.frames_done(), 5u);  // stamps 0.0 .. 0.4
}

TEST(Session, AFailingStepIsReportedByNameAndFrame) {
  Session s(make_pipeline(), make_source(5));
  ASSERT_TRUE(s.set_param("fail_at_frame", std::int64_t{2}).empty());
  const RunOutcome o = s.run();
  EXPECT_EQ(o.state, RunState::kFailed);
  EXPECT_EQ(o.error, "step 'scale' (frame 2): boom");
  EXPECT_EQ(s.frames_done(), 2u);
}

TEST(Session, MissingInputIsAFailureNotACrash) {
  std::vector<MemoryFrameSource::Frame> frames{{0.0, {{"other", Product::make(1.0, 0)}}}};
  Session s(make_pipeline(), std::make_shared<MemoryFrameSource>(frames));
  const RunOutcome o = s.run();
  EXPECT_EQ(o.state, RunState::kFailed);
  EXPECT_NE(o.error.find("input 'value' is missing"), std::string::npos);
}

}  // namespace
}  // namespace agrimap::pipeline

namespace agrimap::pipeline {
namespace {

TEST(Session, EveryParameterReRunsExactlyItsStepsAndThoseDownstream) {
  auto def = make_pipeline();
  const ParamValues base{{"fail_at_frame", std::int64_t{100}}};
  EXPECT_EQ(testing::param_rerun_mismatches(
                def, [] { return make_source(4); }, base),
            std::vector<std::string>{});
  // The check fails when the engine's idea of a step's parameters is wrong: here `gain` is
  // hashed for `offset` instead of `scale`, so changing it re-runs offset and sum only.
  auto wrong = std::make_shared<PipelineDef>(*def);
  for (auto& p : wrong->params) {
    if (p.key == "gain") p.affects = {"offset"};
  }
  const auto found = testing::param_rerun_mismatches(
      wrong, [] { return make_source(4); }, base);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0],
            "test / gain: re-ran { offset sum total } instead of { offset scale sum total }");
}

}  // namespace
}  // namespace agrimap::pipeline
