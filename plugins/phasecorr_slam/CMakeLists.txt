# Phase-correlation orchard/vineyard SLAM (Lepej & Rakun 2016). The occupancy map reuses
# afpcp_slam's probability grid and planar geometry. The phase correlation's DFTs are FFTW's
# (fft.h: ~5x faster than cv::dft at the paper's 1024 px).
find_package(OpenCV REQUIRED COMPONENTS core imgproc)
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFTW3F IMPORTED_TARGET fftw3f)
if(NOT FFTW3F_FOUND)
  message(FATAL_ERROR "phasecorr_slam needs FFTW3 in single precision (pkg-config fftw3f): "
                      "apt-get install libfftw3-dev, or run scripts/install-deps.sh")
endif()
agrimap_add_plugin(phasecorr_slam
  SOURCES plugin.cpp
  LIBRARY_SOURCES config.cpp scan_filter.cpp scan_images.cpp fft.cpp spectra.cpp registration.cpp
                  track.cpp refine.cpp pipelines.cpp
  LIBS agrimap_afpcp_slam opencv_core opencv_imgproc PkgConfig::FFTW3F
  PRESETS presets/paper.json presets/refined.json
  TESTS scan_filter_test.cpp spectra_test.cpp registration_test.cpp track_test.cpp refine_test.cpp
        pipelines_test.cpp
        param_rerun_test.cpp orchard_test.cpp)
# The cross-power spectrum's normalisation loop is vectorised only without errno (sqrt) and trap
# semantics (the division of the other branch); neither changes a result.
set_source_files_properties(spectra.cpp PROPERTIES COMPILE_OPTIONS "-fno-math-errno;-fno-trapping-math")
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
