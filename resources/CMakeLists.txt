# The demo project: its cloud is generated at build time (no binary data in the repository)
# next to a copy of the project file in build/share/agrimap/demo/.
set(demo_dir ${PROJECT_BINARY_DIR}/share/agrimap/demo)
add_executable(agrimap-make-demo demo/make_demo_cloud.cpp)
target_link_libraries(agrimap-make-demo PRIVATE agrimap_io)
agrimap_set_warnings(agrimap-make-demo)
add_custom_command(
  OUTPUT ${demo_dir}/demo_greenhouse.pcd ${demo_dir}/demo.agrimap.json
  COMMAND ${CMAKE_COMMAND} -E make_directory ${demo_dir}
  COMMAND agrimap-make-demo ${demo_dir}/demo_greenhouse.pcd
  COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/demo/demo.agrimap.json
          ${demo_dir}/demo.agrimap.json
  DEPENDS agrimap-make-demo demo/demo.agrimap.json
  COMMENT "Generating the demo greenhouse cloud")
add_custom_target(agrimap_demo_data ALL DEPENDS ${demo_dir}/demo_greenhouse.pcd
                  ${demo_dir}/demo.agrimap.json)
install(DIRECTORY ${demo_dir} DESTINATION ${CMAKE_INSTALL_DATADIR}/agrimap)
