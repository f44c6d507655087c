// The parameter table of uav_lanes: every parameter once, bound to the member its stage reads.
#include "uav_lanes.h"

namespace agrimap::uav {

std::shared_ptr<const pipeline::ParamTable<Config>> param_table() {
  using C = Config;
  using csf::CsfOptions;
  auto t = std::make_shared<pipeline::ParamTable<Config>>();
  t->param("cloth_resolution", "Cloth resolution")
      .range(0.05, 20.0)
      .unit("m")
      .help("Spacing of CSF's cloth particles; coarser bridges larger objects.")
      .bind(&C::ground, &GroundOptions::csf, &CsfOptions::cloth_resolution);
  t->param("rigidness", "Rigidness")
      .range(1, 3)
      .help("CSF's constraint passes: 1 steep slopes, 2 relief, 3 flat terrain.")
      .bind(&C::ground, &GroundOptions::csf, &CsfOptions::rigidness);
  t->param("time_step", "Time step")
      .range(0.01, 2.0)
      .unit("s")
      .help("CSF's simulation time step (0.65 in the CSF paper).")
      .bind(&C::ground, &GroundOptions::csf, &CsfOptions::time_step);
  t->param("iterations", "Iterations")
      .range(1, 10000)
      .help("At most this many cloth simulation steps (it stops earlier once settled).")
      .bind(&C::ground, &GroundOptions::csf, &CsfOptions::iterations);
  t->param("class_threshold", "Classification threshold")
      .range(0.01, 5.0)
      .unit("m")
      .help("Points within this distance of the cloth are ground (LAS class 2).")
      .bind(&C::ground, &GroundOptions::csf, &CsfOptions::class_threshold);
  t->param("slope_smooth", "Slope smoothing")
      .help("CSF's post-processing: put hanging particles beside settled ones onto steep terrain.")
      .bind(&C::ground, &GroundOptions::csf, &CsfOptions::slope_smooth);
  t->param("max_height", "Maximum height")
      .range(0.1, 100.0)
      .unit("m")
      .help(
          "Points higher than this above the cloth are dropped (paper: 2.0 m, the tallest "
          "platform).")
      .bind(&C::ground, &GroundOptions::max_height);
  t->param("unit_m", "Unit of a cloud without CRS")
      .range(0.001, 1000.0)
      .unit("m")
      .help(
          "Metres per coordinate unit of a cloud whose unit is unknown (no CRS; 0.3048 for feet), "
          "so that metre parameters mean metres; 1 for metres or a cloud whose CRS names its "
          "unit.")
      .bind(&C::ground, &GroundOptions::unit_m);
  t->param("tile_points", "Points per tile")
      .range(0, 2'000'000'000)
      .help(
          "A cloud of more points is ground-filtered in overlapping tiles of about this many "
          "points (CSF's memory is one tile's); 0: never tiled.")
      .bind(&C::ground, &GroundOptions::tiles, &TileOptions::tile_points);
  t->param("tile_overlap", "Tile overlap")
      .range(0.0, 1000.0)
      .unit("m")
      .help("Each tile is grown by this on every side: wider than what the cloth must bridge.")
      .bind(&C::ground, &GroundOptions::tiles, &TileOptions::overlap);
  t->param("cell_size", "Grid cell size")
      .range(0.02, 5.0)
      .unit("m")
      .help(
          "Cell edge of the grid map (0.1 m: the label rasters' cell, ~7 points per cell at 700 "
          "points/m2).")
      .bind(&C::grid, &GridOptions::cell_size);
  t->param("height_threshold", "Height threshold")
      .range(0.0, 5.0)
      .unit("m")
      .help("A point higher than this above the cloth counts as non-ground in the grid map.")
      .bind(&C::grid, &GridOptions::height_threshold);
  t->param("full_ratio", "Full ratio")
      .range(0.05, 1.0)
      .help(
          "Share of a cell's points above the height threshold at which it is fully occupied "
          "(the ratios are normalised by it); 1: the plain ratio.")
      .bind(&C::grid, &GridOptions::full_ratio);
  t->param("crop_width_min", "Crop width min")
      .range(0.05, 10.0)
      .unit("m")
      .help("Narrowest crop row of the correlation kernels.")
      .bind(&C::structure, &StructureOptions::crop_width_min);
  t->param("crop_width_max", "Crop width max")
      .range(0.05, 10.0)
      .unit("m")
      .help("Widest crop row of the correlation kernels.")
      .bind(&C::structure, &StructureOptions::crop_width_max);
  t->param("lane_width_min", "Lane width min")
      .range(0.1, 20.0)
      .unit("m")
      .help("Narrowest lane of the kernels (berry 1.0 m, apple 4.0 m).")
      .bind(&C::structure, &StructureOptions::lane_width_min);
  t->param("lane_width_max", "Lane width max")
      .range(0.1, 20.0)
      .unit("m")
      .help("Widest lane of the kernels (berry 1.5 m, apple 4.5 m).")
      .bind(&C::structure, &StructureOptions::lane_width_max);
  t->param("kernel_step", "Kernel step")
      .range(0.01, 5.0)
      .unit("m")
      .help("One kernel per this much of the width ranges (paper: 10 cm).")
      .bind(&C::structure, &StructureOptions::kernel_step);
  t->param("kernel_combination", "Kernel combination")
      .choices({"crossed", "paired"})
      .help("Every crop width with every lane width (crossed) or the i-th with the i-th (paired).")
      .bind(&C::structure, &StructureOptions::combination);
  t->param("kernel_length", "Kernel length")
      .range(0.0, 20.0)
      .unit("m")
      .help("Breadth of the kernels along the rows.")
      .bind(&C::structure, &StructureOptions::kernel_length);
  t->param("smoothing_length", "Moving average")
      .range(0.0, 50.0)
      .unit("m")
      .help("Moving average along the rows after the correlation.")
      .bind(&C::structure, &StructureOptions::smoothing_length);
  t->param("closing_size", "Closing size")
      .range(0.0, 10.0)
      .unit("m")
      .help("Square element of the closing after Otsu's threshold.")
      .bind(&C::structure, &StructureOptions::closing_size);
  t->param("min_end_length", "Minimum end segment")
      .range(0.0, 100.0)
      .unit("m")
      .help("Dead-end edges of the lane graph shorter than this are pruned (paper: 2.0 m).")
      .bind(&C::topology, &TopologyOptions::min_end_length);
  t->param("min_width", "Minimum width")
      .range(0.0, 20.0)
      .unit("m")
      .help("Edges narrower than this in the structure map are pruned (paper: 0.5 m).")
      .bind(&C::topology, &TopologyOptions::min_width);
  t->param("start_goal_file", "Start / goal points")
      .file("GeoJSON (*.geojson *.json)")
      .help(
          "Point features in the CRS taken in pairs (start, goal); empty: the lanes between "
          "detected rows.")
      .bind(&C::lanes, &LaneOptions::start_goal_file);
  t->check([](const C& c) {
    std::vector<pipeline::Issue> e;
    if (c.structure.crop_width_max < c.structure.crop_width_min)
      e.push_back({"crop_width_max", "below crop_width_min"});
    if (c.structure.lane_width_max < c.structure.lane_width_min)
      e.push_back({"lane_width_max", "below lane_width_min"});
    return e;
  });
  return t;
}

}  // namespace agrimap::uav
