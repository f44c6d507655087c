# Helper functions shared by every folder: warnings, unit tests, plugins.

# Warnings per target; -Werror only when AGRIMAP_WERROR is on (CI turns it on).
function(agrimap_set_warnings target)
  # Aggregates with defaulted members are initialised partially on purpose.
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wno-missing-field-initializers)
  if(AGRIMAP_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

# agrimap_add_test(NAME SOURCES ... LIBS ... [LABELS ...])
# One gtest executable per test file, registered with ctest through gtest_discover_tests.
# A test whose sources read ../shared/data (they name shared_data() or
# AGRIMAP_REQUIRE_SHARED_DATA from tests/support/test_files.h) also gets the label `data`:
# scripts/test.sh fails when one of those skipped. A GTEST_SKIP is ctest's "Skipped"
# (gtest_discover_tests matches "[  SKIPPED ]").
function(agrimap_add_test name)
  if(NOT AGRIMAP_BUILD_TESTS)
    return()
  endif()
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  if(NOT ARG_SOURCES)
    message(FATAL_ERROR "agrimap_add_test(${name}): SOURCES is required")
  endif()
  add_executable(${name} ${ARG_SOURCES})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
  target_compile_definitions(${name} PRIVATE
    AGRIMAP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    AGRIMAP_BINARY_DIR="${PROJECT_BINARY_DIR}"
    AGRIMAP_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")
  agrimap_set_warnings(${name})
  if(NOT ARG_LABELS)
    set(ARG_LABELS unit)
  endif()
  foreach(src ${ARG_SOURCES})
    get_filename_component(src ${src} ABSOLUTE)
    if(EXISTS ${src})
      file(STRINGS ${src} reads_data REGEX "shared_data|SHARED_DATA" LIMIT_COUNT 1)
      if(reads_data)
        list(APPEND ARG_LABELS data)
        break()
      endif()
    endif()
  endforeach()
  include(GoogleTest)
  gtest_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_BINARY_DIR} DISCOVERY_TIMEOUT 60)
  # Labels are set on the discovered tests (${name}_TESTS) by a file ctest reads after
  # discovery's own: PROPERTIES LABELS "unit;data" would be flattened into a property "data".
  set(labels_file ${CMAKE_CURRENT_BINARY_DIR}/${name}_labels.cmake)
  file(WRITE ${labels_file} "if(${name}_TESTS)\n  set_tests_properties(\${${name}_TESTS} "
                            "PROPERTIES LABELS \"${ARG_LABELS}\")\nendif()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${labels_file})
endfunction()

# agrimap_add_plugin(NAME SOURCES ... [LIBRARY_SOURCES ...] [LIBS ...] [TESTS ...] [PRESETS ...])
# Builds the algorithm library agrimap_<NAME> (plain C++, testable alone) from
# LIBRARY_SOURCES, the loadable module <NAME> from SOURCES (the thin registration layer)
# into build/lib/agrimap/plugins, and one gtest per file in TESTS. PRESETS (JSON parameter
# sets, core/pipeline/preset.h) are copied beside the plugins into presets/ and installed.
function(agrimap_add_plugin name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBRARY_SOURCES;LIBS;TESTS;PRESETS" ${ARGN})
  if(NOT ARG_SOURCES)
    message(FATAL_ERROR "agrimap_add_plugin(${name}): SOURCES (registration) is required")
  endif()
  if(ARG_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "agrimap_add_plugin(${name}): unknown arguments ${ARG_UNPARSED_ARGUMENTS}")
  endif()
  set(lib agrimap_${name})
  if(ARG_LIBRARY_SOURCES)
    add_library(${lib} STATIC ${ARG_LIBRARY_SOURCES})
    target_include_directories(${lib} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
    target_link_libraries(${lib} PUBLIC agrimap_core ${ARG_LIBS})
    agrimap_set_warnings(${lib})
  else()
    add_library(${lib} INTERFACE)
    target_link_libraries(${lib} INTERFACE agrimap_core ${ARG_LIBS})
  endif()
  set(module agrimap_plugin_${name})
  add_library(${module} MODULE ${ARG_SOURCES})
  target_link_libraries(${module} PRIVATE ${lib})
  set_target_properties(${module} PROPERTIES
    LIBRARY_OUTPUT_DIRECTORY ${AGRIMAP_PLUGIN_OUTPUT_DIR}
    OUTPUT_NAME ${name} PREFIX "" CXX_VISIBILITY_PRESET hidden INSTALL_RPATH "$ORIGIN/..")
  agrimap_set_warnings(${module})
  install(TARGETS ${module} LIBRARY DESTINATION ${AGRIMAP_PLUGIN_INSTALL_DIR})
  set_property(GLOBAL APPEND PROPERTY AGRIMAP_PLUGINS ${module})
  foreach(preset ${ARG_PRESETS})
    get_filename_component(preset_name ${preset} NAME)
    configure_file(${preset} ${AGRIMAP_PLUGIN_OUTPUT_DIR}/presets/${preset_name} COPYONLY)
    install(FILES ${preset} DESTINATION ${AGRIMAP_PLUGIN_INSTALL_DIR}/presets)
  endforeach()
  foreach(test_src ${ARG_TESTS})
    get_filename_component(test_name ${test_src} NAME_WE)
    agrimap_add_test(${name}_${test_name} SOURCES ${test_src} LIBS ${lib})
  endforeach()
endfunction()
