# GUI tests: the workbench under a virtual X server (QOpenGLWidget cannot run on Qt's
# offscreen platform). Label `gui`; run with `ctest -L gui`. Those that read ../shared/data
# are labelled `data` too: a test function without it skips (AGRIMAP_GUI_REQUIRE_SHARED_DATA)
# and the binary then exits with this code, which ctest reports as skipped. (A skip regex on
# the output would report the whole binary skipped even when another function failed.)
find_program(AGRIMAP_XVFB_RUN xvfb-run)
set(AGRIMAP_GUI_SKIP_CODE 77)

# One GUI test executable and its ctest entry under xvfb-run: NAME is the ctest name, the
# executable NAME_test. DEFINES are its compile definitions (paths and binaries it needs),
# DEPENDS the targets it runs, LABELS (default "gui") and TIMEOUT [s] its ctest properties.
function(agrimap_add_gui_test name)
  cmake_parse_arguments(G "" "TIMEOUT" "SOURCES;DEFINES;DEPENDS;LABELS" ${ARGN})
  set(exe ${name}_test)
  add_executable(${exe} ${G_SOURCES})
  set_target_properties(${exe} PROPERTIES
    AUTOMOC ON RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
  target_link_libraries(${exe} PRIVATE agrimap_workbench Qt6::Test)
  target_include_directories(${exe} PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
  target_compile_definitions(${exe} PRIVATE ${G_DEFINES})
  if(G_DEPENDS)
    add_dependencies(${exe} ${G_DEPENDS})
  endif()
  agrimap_set_warnings(${exe})
  if(NOT G_LABELS)
    set(G_LABELS gui)
  endif()
  if(AGRIMAP_XVFB_RUN)
    add_test(NAME ${name}
             COMMAND ${AGRIMAP_XVFB_RUN} -a -s "-screen 0 1600x1000x24" $<TARGET_FILE:${exe}>)
    set_tests_properties(${name} PROPERTIES LABELS "${G_LABELS}" TIMEOUT ${G_TIMEOUT}
                         SKIP_RETURN_CODE ${AGRIMAP_GUI_SKIP_CODE})
  endif()
endfunction()

set(shared_data AGRIMAP_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")
set(skip_code AGRIMAP_GUI_SKIP_CODE=${AGRIMAP_GUI_SKIP_CODE})
set(screenshots AGRIMAP_SCREENSHOT_DIR="${CMAKE_BINARY_DIR}/screenshots")
set(cli AGRIMAP_CLI_BINARY="$<TARGET_FILE:agrimap-cli>")
if(NOT AGRIMAP_XVFB_RUN)
  message(STATUS "xvfb-run not found: the gui tests are built but not registered")
endif()

agrimap_add_gui_test(gui_workbench LABELS gui data TIMEOUT 600
  SOURCES gui_test_main.cpp gui_test_util.cpp view_test.cpp workbench_test.cpp viewing_test.cpp
          preset_test.cpp inspector_images_test.cpp first_contact_test.cpp view_basics_test.cpp
          attributes_test.cpp test_pipeline.cpp
  DEFINES ${shared_data} ${skip_code} ${screenshots}
          AGRIMAP_GUI_BINARY="$<TARGET_FILE:agrimap>"
          AGRIMAP_TRANSLATIONS_DIR="${PROJECT_BINARY_DIR}/share/agrimap/translations"
          AGRIMAP_PLUGIN_DIR="${AGRIMAP_PLUGIN_OUTPUT_DIR}"
          AGRIMAP_DEMO_CLOUD="${PROJECT_BINARY_DIR}/tests/demo_greenhouse.pcd"
  DEPENDS agrimap agrimap_plugin_afpcp_slam agrimap_plugin_agrisim agrimap_plugin_cloud_preprocess
          gui_demo_cloud)

# A greenhouse-like cloud for the box-ROI tests (cloud_preprocess), generated at build time.
add_executable(gui_make_demo_cloud make_demo_cloud.cpp)
target_link_libraries(gui_make_demo_cloud PRIVATE agrimap_io)
agrimap_set_warnings(gui_make_demo_cloud)
add_custom_command(OUTPUT ${PROJECT_BINARY_DIR}/tests/demo_greenhouse.pcd
  COMMAND gui_make_demo_cloud ${PROJECT_BINARY_DIR}/tests/demo_greenhouse.pcd
  DEPENDS gui_make_demo_cloud COMMENT "Generating the GUI tests' greenhouse cloud")
add_custom_target(gui_demo_cloud DEPENDS ${PROJECT_BINARY_DIR}/tests/demo_greenhouse.pcd)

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
agrimap_add_gui_test(gui_edit LABELS gui data TIMEOUT 900
  SOURCES edit_test_main.cpp edit_test.cpp gui_test_util.cpp
  DEFINES ${shared_data} ${skip_code} ${screenshots} ${cli}
  DEPENDS agrimap-cli agrimap_plugin_afpcp_slam)

# One run path: a project choosing the second of two same-type streams gives the same export
# bytes in agrimap-cli and the workbench (streams_test.cpp).
agrimap_add_gui_test(gui_streams TIMEOUT 600 SOURCES streams_test.cpp DEFINES ${cli}
  DEPENDS agrimap-cli agrimap_plugin_cloud_preprocess)

# The lane-graph editor on agrisim's berry scene through uav_lanes (lane_edit_test.cpp).
agrimap_add_gui_test(gui_lane_edit TIMEOUT 900
  SOURCES lane_edit_test.cpp gui_test_util.cpp
  DEFINES ${shared_data} ${screenshots} ${cli}
  DEPENDS agrimap-cli agrimap_plugin_uav_lanes agrimap_plugin_agrisim)

# Manual loop closure on the Intel log through cartographer2d_scan (loop_closure_test.cpp).
agrimap_add_gui_test(gui_loop_closure TIMEOUT 900
  SOURCES loop_closure_test.cpp gui_test_util.cpp
  DEFINES ${shared_data} ${screenshots}
  DEPENDS agrimap_plugin_afpcp_slam)

# The Sweep dock: sweep.csv as a table beside the selected cell's map (sweep_dock_test.cpp).
agrimap_add_gui_test(gui_sweep_dock TIMEOUT 120 SOURCES sweep_dock_test.cpp)
