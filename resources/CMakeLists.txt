# The demo project: an agrisim greenhouse run mapped by AF-PCP SLAM. Its recording is
# simulated at build time (no binary data in the repository) next to a copy of the project
# file in build/share/agrimap/demo/. agrisim is deterministic (same seed, same bytes), so a
# project saved with the input's content hash stays valid across rebuilds.
set(demo_dir ${PROJECT_BINARY_DIR}/share/agrimap/demo)
set(demo_bag ${demo_dir}/greenhouse.bag)
add_custom_command(
  OUTPUT ${demo_bag} ${demo_dir}/demo.agrimap.json ${demo_dir}/demo.expect.json
  COMMAND ${CMAKE_COMMAND} -E make_directory ${demo_dir}
  COMMAND $<TARGET_FILE:agrimap-cli> simulate greenhouse --out ${demo_dir} --quiet
          --set duration=8 --set seed=1
  COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/demo/demo.agrimap.json
          ${CMAKE_CURRENT_SOURCE_DIR}/demo/demo.expect.json ${demo_dir}
  DEPENDS agrimap-cli agrimap_plugin_agrisim demo/demo.agrimap.json demo/demo.expect.json
  COMMENT "Simulating the demo greenhouse recording (agrisim, 8 s)")
add_custom_target(agrimap_demo_data ALL DEPENDS ${demo_bag} ${demo_dir}/demo.agrimap.json)
add_dependencies(agrimap_demo_data agrimap_plugin_afpcp_slam)
install(DIRECTORY ${demo_dir} DESTINATION ${CMAKE_INSTALL_DATADIR}/agrimap)

# docs/ci.md's example gate, run as the CI example runs it (docs/ci/gate.sh) on the demo.
if(AGRIMAP_BUILD_TESTS)
  add_test(NAME ci_gate_demo COMMAND bash ${PROJECT_SOURCE_DIR}/docs/ci/gate.sh
           ${demo_dir}/demo.agrimap.json ${demo_dir}/demo.expect.json
           ${PROJECT_BINARY_DIR}/tests/ci_gate_demo)
  set_tests_properties(ci_gate_demo PROPERTIES LABELS cli
                       ENVIRONMENT "AGRIMAP_CLI=$<TARGET_FILE:agrimap-cli>")
endif()
