# UAV lane mapping (uav-orchard-lane-mapping paper): CSF ground -> grid -> structure map ->
# Voronoi lane graph -> Dijkstra lanes.
add_subdirectory(csf)
find_package(OpenCV REQUIRED COMPONENTS core imgproc)
agrimap_add_plugin(uav_lanes
  SOURCES plugin.cpp
  LIBRARY_SOURCES params.cpp uav_lanes.cpp ground.cpp grid_map.cpp structure.cpp topology.cpp
                  lanes.cpp
  LIBS agrimap_csf opencv_core opencv_imgproc
  PRESETS presets/berry.json presets/apple.json
  TESTS structure_test.cpp topology_test.cpp lanes_test.cpp param_rerun_test.cpp
        uav_e2e_test.cpp)
if(TARGET uav_lanes_uav_e2e_test)
  target_link_libraries(uav_lanes_uav_e2e_test PRIVATE agrimap_agrisim)
endif()
