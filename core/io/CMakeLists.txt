# Readers and writers, one file pair per format. PCL's I/O headers stay inside cloud_io.cpp;
# ROS headers stay inside the ros1_* and rosbag_* sources.
find_package(rosbag_storage REQUIRED)  # catkin-style variables, no imported targets
pkg_check_modules(ROS1 REQUIRED IMPORTED_TARGET rostime roscpp_serialization cpp_common)
find_package(ZLIB REQUIRED)

add_library(agrimap_io SHARED atomic_file.cpp cloud_dataset.cpp cloud_io.cpp dataset.cpp
  export.cpp file_key.cpp ros1_convert.cpp rosbag_dataset.cpp rosbag_writer.cpp
  laser_log_dataset.cpp carmen_log.cpp breezyslam_dat.cpp las_reader.cpp las_dataset.cpp)
target_include_directories(agrimap_io PUBLIC ${PROJECT_SOURCE_DIR}/core)
target_include_directories(agrimap_io SYSTEM PRIVATE ${rosbag_storage_INCLUDE_DIRS})
target_link_libraries(agrimap_io PUBLIC agrimap_model agrimap_pipeline PRIVATE ${PCL_IO_LIBRARIES}
  ${rosbag_storage_LIBRARIES} PkgConfig::ROS1 ZLIB::ZLIB)
agrimap_set_warnings(agrimap_io)
install(TARGETS agrimap_io LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})

agrimap_add_test(io_cloud_io_test SOURCES cloud_io_test.cpp LIBS agrimap_io)
agrimap_add_test(io_transform_tree_test SOURCES transform_tree_test.cpp LIBS agrimap_io)
agrimap_add_test(io_rosbag_test SOURCES rosbag_test.cpp LIBS agrimap_io)
agrimap_add_test(io_rosbag_write_test SOURCES rosbag_write_test.cpp LIBS agrimap_io)
agrimap_add_test(io_las_test SOURCES las_test.cpp LIBS agrimap_io)
agrimap_add_test(io_laser_log_test SOURCES laser_log_test.cpp LIBS agrimap_io ZLIB::ZLIB)
agrimap_add_test(io_dataset_test SOURCES dataset_test.cpp LIBS agrimap_io)
