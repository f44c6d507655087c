# The maize paper's baselines: frame-to-frame GICP odometry and A-LOAM-style LOAM.
find_package(Ceres REQUIRED)
find_package(TBB REQUIRED)
# GCC 12 reports a false -Warray-bounds inside Eigen's SSE loads when it inlines PCL's GICP
# (pcl::PointXYZ's 3-float map read as __m128); only the one file that instantiates it.
set_source_files_properties(gicp_pcl.cpp PROPERTIES COMPILE_OPTIONS -Wno-array-bounds)
agrimap_add_plugin(lidar_odometry
  SOURCES plugin.cpp
  LIBRARY_SOURCES config.cpp track.cpp gicp_pcl.cpp gicp_own.cpp gicp_odometry.cpp
                  loam_features.cpp loam_registration.cpp loam_odometry.cpp pipelines.cpp
  LIBS Ceres::ceres TBB::tbb ${PCL_KDTREE_LIBRARIES} ${PCL_SEARCH_LIBRARIES}
       ${PCL_REGISTRATION_LIBRARIES}
  TESTS gicp_test.cpp loam_test.cpp param_rerun_test.cpp bad_input_test.cpp ground_cut_test.cpp
        maize_e2e_test.cpp
        maize_probe_test.cpp)
foreach(t lidar_odometry_maize_e2e_test lidar_odometry_maize_probe_test)
  if(TARGET ${t})
    target_link_libraries(${t} PRIVATE agrimap_agrisim)
  endif()
endforeach()
