# AF-PCP SLAM (afpcp greenhouse paper) and its Cartographer-style control group.
find_package(Ceres REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc)
agrimap_add_plugin(afpcp_slam
  SOURCES plugin.cpp
  LIBRARY_SOURCES config.cpp cloud_stages.cpp deskew.cpp probability_grid.cpp
                  correlative_matcher.cpp ceres_matcher.cpp local_slam.cpp local_slam_branch.cpp
                  fast_correlative_matcher.cpp pose_graph.cpp pipelines.cpp score_field.cpp
                  degeneracy.cpp free_space.cpp match_quality.cpp
                  quality_report.cpp rematch.cpp manual_closure.cpp
  LIBS Ceres::ceres opencv_core opencv_imgproc
  PRESETS presets/carmen-keyframes.json presets/carmen-keyframes-0.5deg.json
  TESTS cloud_stages_test.cpp deskew_test.cpp fast_correlative_matcher_test.cpp matcher_test.cpp score_field_test.cpp pipelines_test.cpp pose_graph_test.cpp
        param_rerun_test.cpp
        degeneracy_test.cpp free_space_test.cpp match_quality_test.cpp local_slam_branch_test.cpp
        carmen_scan_only_test.cpp
        carmen_planted_failure_test.cpp carmen_manual_closure_test.cpp
        greenhouse_e2e_test.cpp)
if(TARGET afpcp_slam_carmen_manual_closure_test)
  # It writes a project with pose-graph edits and replays it with agrimap-cli.
  target_link_libraries(afpcp_slam_carmen_manual_closure_test PRIVATE agrimap_edit)
  add_dependencies(afpcp_slam_carmen_manual_closure_test agrimap-cli)
endif()
foreach(t afpcp_slam_greenhouse_e2e_test afpcp_slam_deskew_test)
  if(TARGET ${t})
    target_link_libraries(${t} PRIVATE agrimap_agrisim)
  endif()
endforeach()

if(AGRIMAP_BUILD_BENCHMARKS)
  find_package(OpenCV REQUIRED COMPONENTS core imgcodecs)
  add_executable(afpcp_bench bench/afpcp_bench.cpp bench/bench_runs.cpp bench/bench_scenes.cpp
                 bench/bench_real.cpp bench/bench_carmen.cpp)
  target_include_directories(afpcp_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
                             ${OpenCV_INCLUDE_DIRS})
  target_link_libraries(afpcp_bench PRIVATE agrimap_afpcp_slam agrimap_agrisim agrimap_eval
                        agrimap_io opencv_core opencv_imgcodecs)
  set_target_properties(afpcp_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY
                        ${PROJECT_BINARY_DIR}/bench)
  agrimap_set_warnings(afpcp_bench)
  target_compile_definitions(afpcp_bench PRIVATE
                             AGRIMAP_PRESET_DIR="${AGRIMAP_PLUGIN_OUTPUT_DIR}/presets")
endif()
