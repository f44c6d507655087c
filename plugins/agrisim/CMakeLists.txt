find_package(embree 3.13 REQUIRED)
agrimap_add_plugin(agrisim
  SOURCES plugin.cpp
  LIBRARY_SOURCES scene.cpp greenhouse.cpp lidar.cpp motion.cpp greenhouse_sim.cpp
                  greenhouse_pipeline.cpp recording.cpp orchard.cpp laser2d.cpp orchard_pipeline.cpp
                  maize.cpp maize_sim.cpp maize_pipeline.cpp orchard_sim.cpp
                  uav.cpp uav_output.cpp uav_pipeline.cpp
  LIBS embree
  TESTS scene_test.cpp greenhouse_test.cpp motion_test.cpp greenhouse_sim_test.cpp
        orchard_test.cpp maize_test.cpp uav_test.cpp
        pipelines_test.cpp)

if(AGRIMAP_BUILD_BENCHMARKS)
  add_executable(agrisim_bench bench/greenhouse_bench.cpp)
  target_link_libraries(agrisim_bench PRIVATE agrimap_agrisim)
  set_target_properties(agrisim_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY
                        ${PROJECT_BINARY_DIR}/bench)
  agrimap_set_warnings(agrisim_bench)
endif()
