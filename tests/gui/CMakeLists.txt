# GUI tests: the workbench under a virtual X server (QOpenGLWidget cannot run on Qt's
# offscreen platform). Label `gui`; run with `ctest -L gui`. Those that read ../shared/data
# are labelled `data` too: a test function without it skips (AGRIMAP_GUI_REQUIRE_SHARED_DATA)
# and the binary then exits with this code, which ctest reports as skipped. (A skip regex on
# the output would report the whole binary skipped even when another function failed.)
find_program(AGRIMAP_XVFB_RUN xvfb-run)
set(AGRIMAP_GUI_SKIP_CODE 77)

add_executable(gui_workbench_test
  gui_test_main.cpp
  gui_test_util.cpp
  view_test.cpp
  workbench_test.cpp
  viewing_test.cpp
  preset_test.cpp
  inspector_images_test.cpp
  first_contact_test.cpp
  view_basics_test.cpp
  attributes_test.cpp
  test_pipeline.cpp)
set_target_properties(gui_workbench_test PROPERTIES
  AUTOMOC ON RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
target_link_libraries(gui_workbench_test PRIVATE agrimap_workbench Qt6::Test)
target_include_directories(gui_workbench_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_compile_definitions(gui_workbench_test PRIVATE
  AGRIMAP_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data"
  AGRIMAP_GUI_SKIP_CODE=${AGRIMAP_GUI_SKIP_CODE}
  AGRIMAP_SCREENSHOT_DIR="${CMAKE_BINARY_DIR}/screenshots"
  AGRIMAP_GUI_BINARY="$<TARGET_FILE:agrimap>"
  AGRIMAP_TRANSLATIONS_DIR="${PROJECT_BINARY_DIR}/share/agrimap/translations"
  AGRIMAP_PLUGIN_DIR="${AGRIMAP_PLUGIN_OUTPUT_DIR}"
  AGRIMAP_DEMO_CLOUD="${PROJECT_BINARY_DIR}/tests/demo_greenhouse.pcd")
add_dependencies(gui_workbench_test agrimap agrimap_plugin_afpcp_slam agrimap_plugin_agrisim
  agrimap_plugin_cloud_preprocess gui_demo_cloud)

# A greenhouse-like cloud for the box-ROI tests (cloud_preprocess), generated at build time.
add_executable(gui_make_demo_cloud make_demo_cloud.cpp)
target_link_libraries(gui_make_demo_cloud PRIVATE agrimap_io)
agrimap_set_warnings(gui_make_demo_cloud)
add_custom_command(OUTPUT ${PROJECT_BINARY_DIR}/tests/demo_greenhouse.pcd
  COMMAND gui_make_demo_cloud ${PROJECT_BINARY_DIR}/tests/demo_greenhouse.pcd
  DEPENDS gui_make_demo_cloud COMMENT "Generating the GUI tests' greenhouse cloud")
add_custom_target(gui_demo_cloud DEPENDS ${PROJECT_BINARY_DIR}/tests/demo_greenhouse.pcd)
agrimap_set_warnings(gui_workbench_test)

if(AGRIMAP_XVFB_RUN)
  add_test(NAME gui_workbench
           COMMAND ${AGRIMAP_XVFB_RUN} -a -s "-screen 0 1600x1000x24"
                   $<TARGET_FILE:gui_workbench_test>)
  set_tests_properties(gui_workbench PROPERTIES LABELS "gui;data" TIMEOUT 600
                       SKIP_RETURN_CODE ${AGRIMAP_GUI_SKIP_CODE})
else()
  message(STATUS "xvfb-run not found: the gui tests are built but not registered")
endif()

# The demo project opened as scripts/demo.sh opens it, run to the end and photographed.
if(AGRIMAP_XVFB_RUN)
  set(demo_png ${CMAKE_BINARY_DIR}/screenshots/workbench-demo.png)
  add_test(NAME gui_demo_project
           COMMAND sh -c "rm -f '${demo_png}' && ${AGRIMAP_XVFB_RUN} -a -s '-screen 0 1600x1000x24' \
$<TARGET_FILE:agrimap> --project ${PROJECT_BINARY_DIR}/share/agrimap/demo/demo.agrimap.json \
--run --screenshot '${demo_png}' && test -s '${demo_png}'")
  set_tests_properties(gui_demo_project PROPERTIES LABELS gui TIMEOUT 300)
endif()

# Frames/s of the 3D view with 5 M points while the camera moves (docs/benchmarks/gui.md).
add_executable(gui_render_bench render_bench.cpp gui_test_util.cpp)
set_target_properties(gui_render_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
target_link_libraries(gui_render_bench PRIVATE agrimap_render agrimap_io Qt6::Test)
target_include_directories(gui_render_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_compile_definitions(gui_render_bench PRIVATE
  AGRIMAP_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data"
  AGRIMAP_SCREENSHOT_DIR="${CMAKE_BINARY_DIR}/screenshots")
agrimap_set_warnings(gui_render_bench)
# The editing half: map view, gap tool, undo/redo, projects, export (edit_test.cpp).
add_executable(gui_edit_test edit_test_main.cpp edit_test.cpp gui_test_util.cpp)
set_target_properties(gui_edit_test PROPERTIES
  AUTOMOC ON RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
target_link_libraries(gui_edit_test PRIVATE agrimap_workbench Qt6::Test)
target_include_directories(gui_edit_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_compile_definitions(gui_edit_test PRIVATE
  AGRIMAP_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data"
  AGRIMAP_GUI_SKIP_CODE=${AGRIMAP_GUI_SKIP_CODE}
  AGRIMAP_SCREENSHOT_DIR="${CMAKE_BINARY_DIR}/screenshots"
  AGRIMAP_CLI_BINARY="$<TARGET_FILE:agrimap-cli>")
add_dependencies(gui_edit_test agrimap-cli agrimap_plugin_afpcp_slam)
agrimap_set_warnings(gui_edit_test)
if(AGRIMAP_XVFB_RUN)
  add_test(NAME gui_edit
           COMMAND ${AGRIMAP_XVFB_RUN} -a -s "-screen 0 1600x1000x24"
                   $<TARGET_FILE:gui_edit_test>)
  set_tests_properties(gui_edit PROPERTIES LABELS "gui;data" TIMEOUT 900
                       SKIP_RETURN_CODE ${AGRIMAP_GUI_SKIP_CODE})
endif()

# One run path: a project choosing the second of two same-type streams gives the same export
# bytes in agrimap-cli and the workbench (streams_test.cpp).
add_executable(gui_streams_test streams_test.cpp)
set_target_properties(gui_streams_test PROPERTIES
  AUTOMOC ON RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
target_link_libraries(gui_streams_test PRIVATE agrimap_workbench Qt6::Test)
target_compile_definitions(gui_streams_test PRIVATE
  AGRIMAP_CLI_BINARY="$<TARGET_FILE:agrimap-cli>")
add_dependencies(gui_streams_test agrimap-cli agrimap_plugin_cloud_preprocess)
agrimap_set_warnings(gui_streams_test)
if(AGRIMAP_XVFB_RUN)
  add_test(NAME gui_streams
           COMMAND ${AGRIMAP_XVFB_RUN} -a -s "-screen 0 1600x1000x24"
                   $<TARGET_FILE:gui_streams_test>)
  set_tests_properties(gui_streams PROPERTIES LABELS gui TIMEOUT 600)
endif()

# The lane-graph editor on agrisim's berry scene through uav_lanes (lane_edit_test.cpp).
add_executable(gui_lane_edit_test lane_edit_test.cpp gui_test_util.cpp)
set_target_properties(gui_lane_edit_test PROPERTIES
  AUTOMOC ON RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
target_link_libraries(gui_lane_edit_test PRIVATE agrimap_workbench Qt6::Test)
target_include_directories(gui_lane_edit_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_compile_definitions(gui_lane_edit_test PRIVATE
  AGRIMAP_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data"
  AGRIMAP_SCREENSHOT_DIR="${CMAKE_BINARY_DIR}/screenshots"
  AGRIMAP_CLI_BINARY="$<TARGET_FILE:agrimap-cli>")
add_dependencies(gui_lane_edit_test agrimap-cli agrimap_plugin_uav_lanes agrimap_plugin_agrisim)
agrimap_set_warnings(gui_lane_edit_test)
if(AGRIMAP_XVFB_RUN)
  add_test(NAME gui_lane_edit
           COMMAND ${AGRIMAP_XVFB_RUN} -a -s "-screen 0 1600x1000x24"
                   $<TARGET_FILE:gui_lane_edit_test>)
  set_tests_properties(gui_lane_edit PROPERTIES LABELS gui TIMEOUT 900)
endif()

# Manual loop closure on the Intel log through cartographer2d_scan (loop_closure_test.cpp).
add_executable(gui_loop_closure_test loop_closure_test.cpp gui_test_util.cpp)
set_target_properties(gui_loop_closure_test PROPERTIES
  AUTOMOC ON RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
target_link_libraries(gui_loop_closure_test PRIVATE agrimap_workbench Qt6::Test)
target_include_directories(gui_loop_closure_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_compile_definitions(gui_loop_closure_test PRIVATE
  AGRIMAP_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data"
  AGRIMAP_SCREENSHOT_DIR="${CMAKE_BINARY_DIR}/screenshots")
add_dependencies(gui_loop_closure_test agrimap_plugin_afpcp_slam)
agrimap_set_warnings(gui_loop_closure_test)
if(AGRIMAP_XVFB_RUN)
  add_test(NAME gui_loop_closure
           COMMAND ${AGRIMAP_XVFB_RUN} -a -s "-screen 0 1600x1000x24"
                   $<TARGET_FILE:gui_loop_closure_test>)
  set_tests_properties(gui_loop_closure PROPERTIES LABELS gui TIMEOUT 900)
endif()

# The Sweep dock: sweep.csv as a table beside the selected cell's map (sweep_dock_test.cpp).
add_executable(gui_sweep_dock_test sweep_dock_test.cpp)
set_target_properties(gui_sweep_dock_test PROPERTIES
  AUTOMOC ON RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
target_link_libraries(gui_sweep_dock_test PRIVATE agrimap_workbench Qt6::Test)
agrimap_set_warnings(gui_sweep_dock_test)
if(AGRIMAP_XVFB_RUN)
  add_test(NAME gui_sweep_dock
           COMMAND ${AGRIMAP_XVFB_RUN} -a $<TARGET_FILE:gui_sweep_dock_test>)
  set_tests_properties(gui_sweep_dock PROPERTIES LABELS gui TIMEOUT 120)
endif()
