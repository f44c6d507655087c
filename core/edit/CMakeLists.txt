# agrimap_edit: operator corrections on products (undoable, serialisable). No Qt.
add_library(agrimap_edit SHARED apply_edits.cpp edit_json.cpp edit_stack.cpp grid_edit.cpp
  lane_edit.cpp lane_plan.cpp lane_edit_json.cpp lane_snap.cpp
  constraint_edit.cpp)
target_include_directories(agrimap_edit PUBLIC ${PROJECT_SOURCE_DIR}/core)
target_link_libraries(agrimap_edit PUBLIC agrimap_model agrimap_pipeline agrimap_io
                      nlohmann_json::nlohmann_json)
agrimap_set_warnings(agrimap_edit)
install(TARGETS agrimap_edit LIBRARY DESTINATION ${AGRIMAP_LIB_INSTALL_DIR})

agrimap_add_test(edit_grid_edit_test SOURCES grid_edit_test.cpp LIBS agrimap_edit)
agrimap_add_test(edit_edit_json_test SOURCES edit_json_test.cpp LIBS agrimap_edit)
agrimap_add_test(edit_edit_stack_test SOURCES edit_stack_test.cpp LIBS agrimap_edit)
agrimap_add_test(edit_lane_edit_test SOURCES lane_edit_test.cpp LIBS agrimap_edit)
agrimap_add_test(edit_constraint_edit_test SOURCES constraint_edit_test.cpp LIBS agrimap_edit)
