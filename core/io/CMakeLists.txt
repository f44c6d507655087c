# Readers and writers, one file pair per format. PCL's I/O headers stay inside cloud_io.cpp.
add_library(agrimap_io SHARED atomic_file.cpp cloud_dataset.cpp cloud_io.cpp dataset.cpp
  export.cpp)
target_include_directories(agrimap_io PUBLIC ${PROJECT_SOURCE_DIR}/core)
target_link_libraries(agrimap_io PUBLIC agrimap_model agrimap_pipeline PRIVATE ${PCL_IO_LIBRARIES})
agrimap_set_warnings(agrimap_io)
install(TARGETS agrimap_io LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})

agrimap_add_test(io_cloud_io_test SOURCES cloud_io_test.cpp LIBS agrimap_io)
