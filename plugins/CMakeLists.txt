add_subdirectory(cloud_preprocess)
add_subdirectory(agrisim)
# Plugins under construction join the build once their CMakeLists.txt exists.
foreach(p afpcp_slam phasecorr_slam hector_slam uav_lanes lidar_odometry maize_loam)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${p}/CMakeLists.txt)
    add_subdirectory(${p})
  endif()
endforeach()
