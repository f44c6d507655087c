# agrimap: the Qt6 workbench (main window, one controller per dock, session worker thread).
add_library(agrimap_workbench STATIC
  command_line.cpp
  dataset_dock.cpp
  frame_history.cpp
  frame_image.cpp
  inspector_dock.cpp
  edit_command.cpp
  export_dialog.cpp
  gap_tools.cpp
  imu_plot.cpp
  lane_tool.cpp
  layers_dock.cpp
  log_dock.cpp
  main_window.cpp
  main_window_edit.cpp
  map_editor.cpp
  map_editor_lanes.cpp
  map_editor_loops.cpp
  loop_tool.cpp
  param_editors.cpp
  param_panel.cpp
  pipeline_dock.cpp
  product_layers.cpp
  run_compare.cpp
  project_controller.cpp
  roi_editor.cpp
  session_worker.cpp
  settings_dialog.cpp
  startup_script.cpp
  status_panel.cpp
  step_list.cpp
  stream_layers.cpp
  sweep_dock.cpp
  timeline.cpp
  view_controller.cpp
  view_panel.cpp)
set_target_properties(agrimap_workbench PROPERTIES AUTOMOC ON)
target_include_directories(agrimap_workbench PUBLIC ${PROJECT_SOURCE_DIR}/app)
target_link_libraries(agrimap_workbench PUBLIC agrimap_render agrimap_core Qt6::Widgets)
agrimap_set_warnings(agrimap_workbench)

add_executable(agrimap main.cpp)
target_link_libraries(agrimap PRIVATE agrimap_workbench)
target_compile_definitions(agrimap PRIVATE AGRIMAP_VERSION="${PROJECT_VERSION}")
set_target_properties(agrimap PROPERTIES INSTALL_RPATH "$ORIGIN/../${AGRIMAP_LIB_INSTALL_DIR}")
agrimap_set_warnings(agrimap)
install(TARGETS agrimap RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# Translations: lupdate reads only app/ (by default it follows every include into PCL, Eigen
# and Boost and runs for minutes). The .qm files go to build/share/agrimap/translations, where
# main.cpp looks for them relative to the executable, and are installed to the same place.
set(AGRIMAP_TS_FILES
  ${PROJECT_SOURCE_DIR}/translations/agrimap_en.ts
  ${PROJECT_SOURCE_DIR}/translations/agrimap_zh_CN.ts
  ${PROJECT_SOURCE_DIR}/translations/agrimap_de.ts)
set_source_files_properties(${AGRIMAP_TS_FILES} PROPERTIES
  OUTPUT_LOCATION ${PROJECT_BINARY_DIR}/share/agrimap/translations)
file(GLOB_RECURSE AGRIMAP_TR_SOURCES CONFIGURE_DEPENDS
  ${PROJECT_SOURCE_DIR}/app/workbench/*.cpp ${PROJECT_SOURCE_DIR}/app/workbench/*.h
  ${PROJECT_SOURCE_DIR}/app/render/*.cpp ${PROJECT_SOURCE_DIR}/app/render/*.h)
# The plugins' labels and help, copied from their tables by scripts/plugin_strings.py.
list(APPEND AGRIMAP_TR_SOURCES ${PROJECT_SOURCE_DIR}/translations/plugin_strings.cpp)
qt_add_translations(agrimap
  TS_FILES ${AGRIMAP_TS_FILES}
  SOURCES ${AGRIMAP_TR_SOURCES}
  INCLUDE_DIRECTORIES ${PROJECT_SOURCE_DIR}/app
  LUPDATE_OPTIONS -no-obsolete -locations none
  QM_FILES_OUTPUT_VARIABLE AGRIMAP_QM_FILES)
install(FILES ${AGRIMAP_QM_FILES} DESTINATION ${CMAKE_INSTALL_DATADIR}/agrimap/translations)
