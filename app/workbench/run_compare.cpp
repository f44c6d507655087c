#include "workbench/run_compare.h"

namespace agrimap::workbench {

RunFigures compute_figures(const KeptRun& run, const Trajectory* reference) {
  RunFigures f;
  f.frames = run.frames;
  if (!run.trajectory) {
    f.error = "the run made no trajectory";
    return f;
  }
  const Trajectory& est = *run.trajectory;
  f.poses = est.size();
  f.path_length = est.path_length();
  if (!reference) return f;
  // A SLAM map frame is arbitrary: align rigidly before comparing (evo's --align), and
  // accept stamps 10 ms apart (the simulator's truth is sampled, not per frame).
  eval::ApeOptions ape_opt;
  ape_opt.alignment = eval::Alignment::kSE3;
  ape_opt.association.max_diff = 0.01;
  auto ape = eval::compute_ape(*reference, est, ape_opt);
  if (!ape.ok()) {
    f.error = ape.error();
    return f;
  }
  f.ape_rmse = ape->translation.rmse;
  f.ape_max = ape->translation.max;
  eval::RpeOptions rpe_opt;
  rpe_opt.alignment = eval::Alignment::kSE3;
  rpe_opt.association = ape_opt.association;
  auto rpe = eval::compute_rpe(*reference, est, rpe_opt);
  if (!rpe.ok()) {
    f.error = rpe.error();
    return f;
  }
  f.rpe_rmse = rpe->translation.rmse;
  f.rpe_rot_rmse = rpe->rotation.rmse;
  return f;
}

}  // namespace agrimap::workbench
