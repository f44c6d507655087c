# agrimap_run: the one run path of the CLI and the workbench (run specs from project files,
# parameter resolution, stream binding, export, provenance). No Qt.
add_library(agrimap_run SHARED bind_source.cpp pipeline_fit.cpp run_export.cpp run_spec.cpp)
target_include_directories(agrimap_run PUBLIC ${PROJECT_SOURCE_DIR}/core)
target_link_libraries(agrimap_run PUBLIC agrimap_model agrimap_pipeline agrimap_io agrimap_edit)
agrimap_set_warnings(agrimap_run)
install(TARGETS agrimap_run LIBRARY DESTINATION ${AGRIMAP_LIB_INSTALL_DIR})

agrimap_add_test(run_run_spec_test SOURCES run_spec_test.cpp LIBS agrimap_run)
agrimap_add_test(run_pipeline_fit_test SOURCES pipeline_fit_test.cpp LIBS agrimap_run)
agrimap_add_test(run_run_export_test SOURCES run_export_test.cpp LIBS agrimap_run)
