add_library(agrimap_pipeline SHARED
  context.cpp frame_source.cpp hash.cpp param.cpp param_json.cpp pipeline.cpp product.cpp
  json_doc.cpp preset.cpp project.cpp registry.cpp registry_presets.cpp session.cpp
  step_cache.cpp suggest.cpp)
target_include_directories(agrimap_pipeline PUBLIC ${PROJECT_SOURCE_DIR}/core)
target_link_libraries(agrimap_pipeline PUBLIC agrimap_model nlohmann_json::nlohmann_json PRIVATE PkgConfig::XXHASH ${CMAKE_DL_LIBS})
agrimap_set_warnings(agrimap_pipeline)
install(TARGETS agrimap_pipeline LIBRARY DESTINATION ${AGRIMAP_LIB_INSTALL_DIR})

agrimap_add_test(pipeline_param_test SOURCES param_test.cpp LIBS agrimap_pipeline)
agrimap_add_test(pipeline_session_test SOURCES session_test.cpp LIBS agrimap_pipeline Threads::Threads)

configure_file(version.h.in ${PROJECT_BINARY_DIR}/generated/pipeline/version.h @ONLY)
target_include_directories(agrimap_pipeline PUBLIC ${PROJECT_BINARY_DIR}/generated)
agrimap_add_test(pipeline_project_test SOURCES project_test.cpp LIBS agrimap_pipeline)
agrimap_add_test(pipeline_registry_test SOURCES registry_test.cpp LIBS agrimap_pipeline)
if(AGRIMAP_BUILD_TESTS)
  foreach(p good bad_version bad_abi)
    add_library(test_${p} MODULE testdata/${p}_plugin.cpp)
    target_link_libraries(test_${p} PRIVATE agrimap_pipeline)
    set_target_properties(test_${p} PROPERTIES PREFIX "" LIBRARY_OUTPUT_DIRECTORY
                          ${PROJECT_BINARY_DIR}/tests/plugins CXX_VISIBILITY_PRESET hidden)
    add_dependencies(pipeline_registry_test test_${p})
  endforeach()
endif()
agrimap_add_test(pipeline_suggest_test SOURCES suggest_test.cpp LIBS agrimap_pipeline)
agrimap_add_test(pipeline_preset_test SOURCES preset_test.cpp LIBS agrimap_pipeline)
