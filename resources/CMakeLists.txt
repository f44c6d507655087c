# The demo project: an agrisim greenhouse run mapped by AF-PCP SLAM. Its recording is
# simulated at build time (no binary data in the repository) next to a copy of the project
# file in build/share/agrimap/demo/. agrisim is deterministic (same seed, same bytes), so a
# project saved with the input's content hash stays valid across rebuilds.
set(demo_dir ${PROJECT_BINARY_DIR}/share/agrimap/demo)
set(demo_bag ${demo_dir}/greenhouse.bag)
add_custom_command(
  OUTPUT ${demo_bag} ${demo_dir}/demo.agrimap.json
  COMMAND ${CMAKE_COMMAND} -E make_directory ${demo_dir}
  COMMAND $<TARGET_FILE:agrimap-cli> simulate greenhouse --out ${demo_dir} --quiet
          --set duration=8 --set seed=1
  COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/demo/demo.agrimap.json
          ${demo_dir}/demo.agrimap.json
  DEPENDS agrimap-cli agrimap_plugin_agrisim demo/demo.agrimap.json
  COMMENT "Simulating the demo greenhouse recording (agrisim, 8 s)")
add_custom_target(agrimap_demo_data ALL DEPENDS ${demo_bag} ${demo_dir}/demo.agrimap.json)
add_dependencies(agrimap_demo_data agrimap_plugin_afpcp_slam)
install(DIRECTORY ${demo_dir} DESTINATION ${CMAKE_INSTALL_DATADIR}/agrimap)
