# agrimap-cli: headless, links core and loads plugins; never Qt Widgets.
add_executable(agrimap-cli main.cpp cancel.cpp eval_command.cpp info_command.cpp plugins_command.cpp report.cpp
  run_command.cpp simulate_command.cpp eval_inputs.cpp eval_map_command.cpp eval_lanes_command.cpp
  eval_ground_command.cpp check_command.cpp check_expect.cpp sweep_command.cpp sweep_grid.cpp
  sweep_report.cpp sweep_table.cpp sweep_plot.cpp sweep_slurm.cpp process_pool.cpp)
# OpenCV draws the plots of `sweep` (imgproc) and writes them as PNG (imgcodecs).
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
# PCL I/O reads per-point label fields of PCD / PLY files for `eval ground`.
target_link_libraries(agrimap-cli PRIVATE agrimap_core CLI11::CLI11 nlohmann_json::nlohmann_json
  ${PCL_IO_LIBRARIES} opencv_core opencv_imgproc opencv_imgcodecs)
set_target_properties(agrimap-cli PROPERTIES INSTALL_RPATH "$ORIGIN/../${AGRIMAP_LIB_INSTALL_DIR}")
agrimap_set_warnings(agrimap-cli)
install(TARGETS agrimap-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
