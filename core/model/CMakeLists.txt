add_library(agrimap_model SHARED cloud.cpp roi.cpp atomic_file.cpp text_fields.cpp trajectory.cpp
  occupancy_grid.cpp laser_scan.cpp odometry.cpp transform_tree.cpp lane_graph.cpp
  lane_route.cpp pose_graph_2d.cpp)
target_include_directories(agrimap_model PUBLIC ${PROJECT_SOURCE_DIR}/core)
target_include_directories(agrimap_model SYSTEM PUBLIC ${PCL_INCLUDE_DIRS})
target_link_libraries(agrimap_model PUBLIC Eigen3::Eigen ${PCL_COMMON_LIBRARIES})
agrimap_set_warnings(agrimap_model)
install(TARGETS agrimap_model LIBRARY DESTINATION ${AGRIMAP_LIB_INSTALL_DIR})

agrimap_add_test(model_roi_test SOURCES roi_test.cpp LIBS agrimap_model)
agrimap_add_test(model_trajectory_test SOURCES trajectory_test.cpp LIBS agrimap_model)
agrimap_add_test(model_occupancy_grid_test SOURCES occupancy_grid_test.cpp LIBS agrimap_model)
agrimap_add_test(model_lane_graph_test SOURCES lane_graph_test.cpp LIBS agrimap_model)
