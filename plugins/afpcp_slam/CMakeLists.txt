# AF-PCP SLAM (afpcp greenhouse paper) and its Cartographer-style control group.
find_package(Ceres REQUIRED)
agrimap_add_plugin(afpcp_slam
  SOURCES plugin.cpp
  LIBRARY_SOURCES config.cpp cloud_stages.cpp deskew.cpp probability_grid.cpp
                  correlative_matcher.cpp ceres_matcher.cpp local_slam.cpp
                  fast_correlative_matcher.cpp pose_graph.cpp pipelines.cpp
  LIBS Ceres::ceres
  TESTS cloud_stages_test.cpp deskew_test.cpp matcher_test.cpp pipelines_test.cpp pose_graph_test.cpp
        greenhouse_e2e_test.cpp)
if(TARGET afpcp_slam_greenhouse_e2e_test)
  target_link_libraries(afpcp_slam_greenhouse_e2e_test PRIVATE agrimap_agrisim)
endif()
