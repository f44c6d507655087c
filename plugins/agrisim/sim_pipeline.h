// The skeleton every agrisim pipeline shares: its Config is the simulator's own run struct,
// bound by the table (defaults from the struct's member initialisers), and one batch step
// "simulate" reads all of it and writes one exportable product, which `run` exports. Also the
// parameters every simulated robot run declares: wheel-odometry errors, seed, compression.
#pragma once

#include <memory>
#include <string>
#include <utility>

#include "model/expected.h"
#include "motion.h"
#include "pipeline/exportable.h"
#include "pipeline/pipeline.h"

namespace agrimap::agrisim {

// What a pipeline shows besides its parameters.
struct SimPipelineText {
  std::string id;
  std::string label;
  std::string description;
  std::string product;  // the exportable "simulate" writes, e.g. "recording"
};

// Builds the table with `declare`, then the step: `simulate(const Run&, pipeline::Context&)
// -> Expected<Result>` runs the simulator, `publish(Result&&, const Run&, pipeline::Context&)
// -> pipeline::ExportablePtr` logs a summary and wraps the result as the product.
template <class Run, class Simulate, class Publish>
std::shared_ptr<const pipeline::PipelineDef> make_sim_pipeline(
    SimPipelineText text, void (*declare)(pipeline::ParamTable<Run>&), Simulate simulate,
    Publish publish) {
  auto table = std::make_shared<pipeline::ParamTable<Run>>();
  declare(*table);
  pipeline::PipelineBuilder<Run> b(std::move(text.id), std::move(text.label), std::move(table));
  b.description(std::move(text.description));
  b.exports({text.product});
  b.step(pipeline::StepDef::batch("simulate", "Simulate").writes({text.product}),
         [simulate, publish, product = text.product](const Run& run, pipeline::StepIO& io,
                                                     pipeline::Context& ctx) -> Status {
           auto result = simulate(run, ctx);
           if (!result.ok()) return Error{result.error()};
           io.output(product, publish(std::move(*result), run, ctx));
           return {};
         });
  return b.build();
}

// "seed", for the caller to bind to every seed member of its run (one value for all).
template <class Run>
pipeline::ParamDecl<Run>& declare_seed(pipeline::ParamTable<Run>& t) {
  return t.param("seed", "Seed").range(0, 2147483647).help("Same seed, same bytes.");
}

// The parameters of a robot run, in this order: the wheel errors of `Run::odometry` (an
// OdometryModel), "seed" bound to `Run::seed` and to the scene's seed at `scene_seed` (a
// member path), and "compression" of the bag, bound to the Compression `Run::compression`.
template <class Run, class... SceneSeed>
void declare_robot_params(pipeline::ParamTable<Run>& t, SceneSeed... scene_seed) {
  t.param("odom_left_error", "Left wheel error")
      .range(-0.1, 0.1)
      .help("Relative radius error of the left wheel.")
      .bind(&Run::odometry, &OdometryModel::left_scale_error);
  t.param("odom_right_error", "Right wheel error")
      .range(-0.1, 0.1)
      .help("Relative radius error of the right wheel.")
      .bind(&Run::odometry, &OdometryModel::right_scale_error);
  t.param("odom_slip", "Wheel slip")
      .range(0, 0.5)
      .help("Relative speed noise per wheel.")
      .bind(&Run::odometry, &OdometryModel::slip_noise);
  declare_seed(t).bind(&Run::seed).bind(scene_seed...);
  t.param("compression", "Bag compression")
      .choices({"none", "lz4", "bz2"})
      .help("Chunk compression.")
      .bind(&Run::compression);
}

}  // namespace agrimap::agrisim
