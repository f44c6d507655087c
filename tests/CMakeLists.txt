# End-to-end tests through the CLI and the GUI. Unit tests sit beside the code.
agrimap_add_test(cli_test SOURCES cli/cli_test.cpp cli/eval_cli_test.cpp cli/repro_cli_test.cpp
                 cli/preset_cli_test.cpp cli/usage_cli_test.cpp cli/check_cli_test.cpp
                 cli/sweep_cli_test.cpp cli/formats_cli_test.cpp
                 LIBS nlohmann_json::nlohmann_json LABELS cli)
add_dependencies(cli_test agrimap-cli agrimap_plugin_cloud_preprocess agrimap_plugin_agrisim
                 agrimap_plugin_afpcp_slam agrimap_demo_data)

# `sweep --slurm` through a single-node Slurm started in a temporary folder; SKIPPED (77)
# with the reason when slurm-wlm or munge is not installed (scripts/install-deps.sh tries).
add_test(NAME slurm_sweep COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/slurm_sweep_test.sh
         $<TARGET_FILE:agrimap-cli> ${PROJECT_BINARY_DIR}/share/agrimap/demo)
set_tests_properties(slurm_sweep PROPERTIES LABELS cli SKIP_RETURN_CODE 77 TIMEOUT 300)

add_test(NAME linkage COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_linkage.sh ${PROJECT_BINARY_DIR})
set_tests_properties(linkage PROPERTIES LABELS cli)

if(AGRIMAP_BUILD_GUI)
  add_subdirectory(gui)
  # Every tr() string in app/ has a German and a Simplified Chinese translation.
  add_test(NAME translations COMMAND /usr/bin/python3
           ${CMAKE_CURRENT_SOURCE_DIR}/check_translations.py ${PROJECT_SOURCE_DIR}
           $<TARGET_FILE:Qt6::lupdate>)
  set_tests_properties(translations PROPERTIES LABELS gui)
  # translations/plugin_strings.cpp still matches what the plugins' tables say.
  add_test(NAME plugin_strings COMMAND /usr/bin/python3
           ${PROJECT_SOURCE_DIR}/scripts/plugin_strings.py $<TARGET_FILE:agrimap-cli>
           ${PROJECT_SOURCE_DIR}/translations/plugin_strings.cpp --check)
  set_tests_properties(plugin_strings PROPERTIES LABELS gui)
endif()

# `agrimap-cli run` with a project's map edits (core/edit).
agrimap_add_test(cli_edit_run_test SOURCES cli/edit_run_test.cpp LIBS agrimap_edit agrimap_io
                 nlohmann_json::nlohmann_json
                 LABELS cli)
add_dependencies(cli_edit_run_test agrimap-cli agrimap_plugin_afpcp_slam)

# `agrimap-cli run` with a project's lane-graph edits on uav_lanes (agrisim's berry scene).
agrimap_add_test(cli_lane_edit_run_test SOURCES cli/lane_edit_run_test.cpp LIBS agrimap_edit
                 nlohmann_json::nlohmann_json LABELS cli)
add_dependencies(cli_lane_edit_run_test agrimap-cli agrimap_plugin_uav_lanes agrimap_plugin_agrisim)
