# Readers and writers, one folder per format. PCL's I/O headers stay inside cloud/cloud_io.cpp;
# ROS headers stay inside the ros1/ sources.
find_package(rosbag_storage REQUIRED)  # catkin-style variables, no imported targets
pkg_check_modules(ROS1 REQUIRED IMPORTED_TARGET rostime roscpp_serialization cpp_common)
find_package(ZLIB REQUIRED)
find_package(GDAL 3.6 CONFIG REQUIRED)  # GeoTIFF export; headers stay in geotiff_writer.cpp
# ROS 2 bags: rosbag2 sqlite3 and MCAP chunks (zstd, lz4); headers stay in their .cpp files.
pkg_check_modules(ROS2DEPS REQUIRED IMPORTED_TARGET sqlite3 libzstd)
find_package(yaml-cpp REQUIRED)  # Nav2 map YAML reading; headers stay in grid_map_io.cpp

# What every format shares stays at the top; each format has its own folder.
add_library(agrimap_io SHARED dataset.cpp export.cpp file_key.cpp memory_budget.cpp read_ahead.cpp
  provenance.cpp
  trajectory_export.cpp
  cloud/cloud_dataset.cpp cloud/cloud_io.cpp cloud/ply_writer.cpp
  ros1/ros1_convert.cpp ros1/rosbag_dataset.cpp ros1/rosbag_writer.cpp
  ros2/cdr_reader.cpp ros2/ros2_messages.cpp ros2/ros2_dataset.cpp ros2/rosbag2_sqlite.cpp
  ros2/mcap_records.cpp ros2/mcap_dataset.cpp
  laser_logs/laser_log_dataset.cpp laser_logs/carmen_log.cpp laser_logs/breezyslam_dat.cpp
  las/las_reader.cpp las/las_dataset.cpp las/las_fields.cpp cloud/point_fields.cpp
  grid/grid_map_io.cpp grid/geotiff_writer.cpp grid/geotiff_reader.cpp
  geo/geojson.cpp geo/lane_files.cpp)
target_include_directories(agrimap_io PUBLIC ${PROJECT_SOURCE_DIR}/core)
target_include_directories(agrimap_io SYSTEM PRIVATE ${rosbag_storage_INCLUDE_DIRS})
target_link_libraries(agrimap_io PUBLIC agrimap_model agrimap_pipeline PRIVATE ${PCL_IO_LIBRARIES}
  ${rosbag_storage_LIBRARIES} PkgConfig::ROS1 ZLIB::ZLIB GDAL::GDAL
  PkgConfig::ROS2DEPS PkgConfig::LZ4 yaml-cpp)
agrimap_set_warnings(agrimap_io)
install(TARGETS agrimap_io LIBRARY DESTINATION ${AGRIMAP_LIB_INSTALL_DIR})

agrimap_add_test(io_cloud_io_test SOURCES cloud/cloud_io_test.cpp LIBS agrimap_io)
agrimap_add_test(io_ply_writer_test SOURCES cloud/ply_writer_test.cpp LIBS agrimap_io
                 ${PCL_IO_LIBRARIES})
agrimap_add_test(io_transform_tree_test SOURCES transform_tree_test.cpp LIBS agrimap_io)
agrimap_add_test(io_rosbag_test SOURCES ros1/rosbag_test.cpp LIBS agrimap_io)
agrimap_add_test(io_ros1_convert_test SOURCES ros1/ros1_convert_test.cpp LIBS agrimap_io PkgConfig::ROS1)
if(TARGET io_ros1_convert_test)
  target_include_directories(io_ros1_convert_test SYSTEM PRIVATE ${rosbag_storage_INCLUDE_DIRS})
endif()
agrimap_add_test(io_read_ahead_test SOURCES read_ahead_test.cpp LIBS agrimap_io)
agrimap_add_test(io_memory_budget_test SOURCES memory_budget_test.cpp LIBS agrimap_io)
agrimap_add_test(io_rosbag_write_test SOURCES ros1/rosbag_write_test.cpp LIBS agrimap_io)
agrimap_add_test(io_las_test SOURCES las/las_test.cpp LIBS agrimap_io)
agrimap_add_test(io_laser_log_test SOURCES laser_logs/laser_log_test.cpp LIBS agrimap_io ZLIB::ZLIB)
agrimap_add_test(io_dataset_test SOURCES dataset_test.cpp LIBS agrimap_io)
agrimap_add_test(io_export_test SOURCES export_test.cpp LIBS agrimap_io GDAL::GDAL)
agrimap_add_test(io_ros2_bag_test SOURCES ros2/ros2_bag_test.cpp LIBS agrimap_io PkgConfig::ROS2DEPS PkgConfig::LZ4 ZLIB::ZLIB)
agrimap_add_test(io_cdr_test SOURCES ros2/cdr_test.cpp LIBS agrimap_io)
agrimap_add_test(io_geojson_test SOURCES geo/geojson_test.cpp LIBS agrimap_io)
agrimap_add_test(io_map_read_test SOURCES grid/grid_map_io_test.cpp grid/geotiff_reader_test.cpp LIBS agrimap_io)

# libFuzzer harnesses for the hand-written parsers (CDR, MCAP, LAS, CARMEN). Needs clang:
#   CC=clang-14 CXX=clang++-14 cmake -B build-fuzz -DAGRIMAP_FUZZ=ON ... && ninja fuzz_short
# agrimap_io itself is then built with coverage and AddressSanitizer instrumentation.
option(AGRIMAP_FUZZ "Build libFuzzer harnesses for the hand-written parsers (clang)" OFF)
set(AGRIMAP_FUZZ_SECONDS 30 CACHE STRING "Run time of each harness in the fuzz_short target [s]")
if(AGRIMAP_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "AGRIMAP_FUZZ needs clang (e.g. CXX=clang++-14 with libclang-rt-14-dev)")
  endif()
  target_compile_options(agrimap_io PRIVATE -fsanitize=fuzzer-no-link,address,undefined
                         -fno-omit-frame-pointer)
  target_link_options(agrimap_io PRIVATE -fsanitize=address,undefined)
  set(fuzz_runs)
  foreach(f cdr mcap las carmen)
    add_executable(fuzz_${f} fuzz/fuzz_${f}.cpp)
    target_link_libraries(fuzz_${f} PRIVATE agrimap_io)
    target_compile_options(fuzz_${f} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_options(fuzz_${f} PRIVATE -fsanitize=fuzzer,address,undefined)
    set_target_properties(fuzz_${f} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
    agrimap_set_warnings(fuzz_${f})
    # The corpus grows in the build tree; the checked-in seeds are read-only inputs.
    list(APPEND fuzz_runs COMMAND ${CMAKE_COMMAND} -E make_directory
         ${PROJECT_BINARY_DIR}/fuzz/corpus_${f}
         COMMAND $<TARGET_FILE:fuzz_${f}> -max_total_time=${AGRIMAP_FUZZ_SECONDS}
         -rss_limit_mb=2048 -timeout=10 ${PROJECT_BINARY_DIR}/fuzz/corpus_${f}
         ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/seeds/${f})
  endforeach()
  add_custom_target(fuzz_short ${fuzz_runs} WORKING_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz
                    DEPENDS fuzz_cdr fuzz_mcap fuzz_las fuzz_carmen
                    COMMENT "Running each parser fuzzer for ${AGRIMAP_FUZZ_SECONDS} s" VERBATIM)
endif()

# LAS CRS (GeoTIFF keys, WKT VLR) through GDAL, and the extra-bytes descriptors.
target_sources(agrimap_io PRIVATE las/las_vlr.cpp)
# MCAP writer (ROS 2 CDR messages, ros2msg schemas, zstd/lz4 chunks, summary).
target_sources(agrimap_io PRIVATE ros2/ros2_encode.cpp ros2/mcap_writer.cpp)
agrimap_add_test(io_mcap_write_test SOURCES ros2/mcap_write_test.cpp LIBS agrimap_io PkgConfig::ROS2DEPS)

# Independent decoders (npm @mcap/core, @foxglove/rosmsg2-serialization; scripts/install-deps.sh
# runs `npm ci` in tests/mcap_js) read an MCAP file written by write_mcap.
if(AGRIMAP_BUILD_TESTS)
  add_executable(mcap_js_write_fixture ${PROJECT_SOURCE_DIR}/tests/mcap_js/write_fixture.cpp)
  target_link_libraries(mcap_js_write_fixture PRIVATE agrimap_io nlohmann_json::nlohmann_json)
  set_target_properties(mcap_js_write_fixture PROPERTIES RUNTIME_OUTPUT_DIRECTORY
                        ${PROJECT_BINARY_DIR}/tests)
  agrimap_set_warnings(mcap_js_write_fixture)
  find_program(AGRIMAP_NODE node)
  if(AGRIMAP_NODE)
    add_test(NAME io_mcap_js_crosscheck
             COMMAND ${AGRIMAP_NODE} check.mjs $<TARGET_FILE:mcap_js_write_fixture>
                     ${PROJECT_BINARY_DIR}/mcap_js_crosscheck
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}/tests/mcap_js)
    set_tests_properties(io_mcap_js_crosscheck PROPERTIES LABELS unit TIMEOUT 120)
  else()
    message(STATUS "node not found: the MCAP JavaScript cross-check test is not registered")
  endif()
endif()

# Read throughput vs a plain sequential read, and the 1 GB bag open time (scripts/bench-io.sh).
if(AGRIMAP_BUILD_BENCHMARKS)
  add_executable(io_bench bench/io_bench.cpp)
  target_include_directories(io_bench SYSTEM PRIVATE ${rosbag_storage_INCLUDE_DIRS})
  target_link_libraries(io_bench PRIVATE agrimap_io ${rosbag_storage_LIBRARIES} PkgConfig::ROS1)
  set_target_properties(io_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
  agrimap_set_warnings(io_bench)
endif()

# LAS 1.4 writer (agrisim's UAV scene), round-trip tested against las_reader.
target_sources(agrimap_io PRIVATE las/las_writer.cpp las/las_frame_writer.cpp)
agrimap_add_test(io_las_writer_test SOURCES las/las_writer_test.cpp LIBS agrimap_io)
agrimap_add_test(io_las_round_trip_test SOURCES las/las_round_trip_test.cpp LIBS agrimap_io)
agrimap_add_test(io_las_fields_test SOURCES las/las_fields_test.cpp LIBS agrimap_io)
agrimap_add_test(io_las_damage_test SOURCES las/las_damage_test.cpp LIBS agrimap_io)
