# Phase-correlation orchard/vineyard SLAM (Lepej & Rakun 2016). The occupancy map reuses
# afpcp_slam's probability grid and planar geometry.
find_package(OpenCV REQUIRED COMPONENTS core imgproc)
agrimap_add_plugin(phasecorr_slam
  SOURCES plugin.cpp
  LIBRARY_SOURCES config.cpp scan_filter.cpp scan_images.cpp registration.cpp track.cpp refine.cpp
                  pipelines.cpp
  LIBS agrimap_afpcp_slam opencv_core opencv_imgproc
  PRESETS presets/paper.json presets/refined.json
  TESTS scan_filter_test.cpp registration_test.cpp track_test.cpp refine_test.cpp
        pipelines_test.cpp
        param_rerun_test.cpp orchard_test.cpp)
if(TARGET phasecorr_slam_orchard_test)
  target_link_libraries(phasecorr_slam_orchard_test PRIVATE agrimap_agrisim agrimap_eval)
endif()

if(AGRIMAP_BUILD_BENCHMARKS)
  add_executable(phasecorr_fft_bench bench/fft_bench.cpp)
  target_include_directories(phasecorr_fft_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(phasecorr_fft_bench PRIVATE agrimap_phasecorr_slam opencv_core)
  set_target_properties(phasecorr_fft_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY
                        ${PROJECT_BINARY_DIR}/bench)
  agrimap_set_warnings(phasecorr_fft_bench)
endif()
