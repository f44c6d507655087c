# UAV lane mapping (uav-orchard-lane-mapping paper): CSF ground -> grid -> structure map ->
# Voronoi lane graph -> Dijkstra lanes.
add_subdirectory(csf)
find_package(OpenCV REQUIRED COMPONENTS core imgproc)
agrimap_add_plugin(uav_lanes
  SOURCES plugin.cpp
  LIBRARY_SOURCES params.cpp uav_lanes.cpp ground.cpp ground_tiles.cpp grid_map.cpp structure.cpp topology.cpp
                  lanes.cpp
  LIBS agrimap_csf opencv_core opencv_imgproc
  PRESETS presets/berry.json presets/apple.json
  TESTS grid_map_test.cpp ground_test.cpp structure_test.cpp topology_test.cpp lanes_test.cpp param_rerun_test.cpp
        uav_e2e_test.cpp)
foreach(t uav_lanes_uav_e2e_test uav_lanes_ground_test)
  if(TARGET ${t})
    target_link_libraries(${t} PRIVATE agrimap_agrisim)
  endif()
endforeach()
# The benchmarks (docs/benchmarks/uav.md): Table 4's rAoC of random routes, the lanes and the
# reference lanes (bench/tables.sh); CSF against the aerial files' class 2, its sensitivity and
# a grid-minimum baseline (bench/aerial.sh); reading, hashing and writing a large cloud in each
# format (Speed).
if(AGRIMAP_BUILD_BENCHMARKS)
  foreach(bench raoc ground export)
    add_executable(uav_${bench}_bench bench/${bench}_bench.cpp)
    target_link_libraries(uav_${bench}_bench PRIVATE agrimap_csf agrimap_core)
    set_target_properties(uav_${bench}_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY
                          ${PROJECT_BINARY_DIR}/bench)
    agrimap_set_warnings(uav_${bench}_bench)
  endforeach()
endif()
