# agrimap — desktop mapping workbench for agricultural robots.
cmake_minimum_required(VERSION 3.25)
project(agrimap VERSION 0.1.0 LANGUAGES C CXX)  # C: Debian's VTK links VTK::mpi

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(AGRIMAP_WERROR "Treat compiler warnings as errors" OFF)
option(AGRIMAP_BUILD_GUI "Build the Qt6/VTK workbench" ON)
option(AGRIMAP_BUILD_TESTS "Build the tests" ON)
option(AGRIMAP_BUILD_BENCHMARKS "Build the benchmarks" ON)

find_program(AGRIMAP_CCACHE ccache)
if(AGRIMAP_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_C_COMPILER_LAUNCHER ${AGRIMAP_CCACHE})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${AGRIMAP_CCACHE})
endif()

# Install-like layout inside the build tree: build/bin, build/lib/agrimap/plugins.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
set(AGRIMAP_PLUGIN_OUTPUT_DIR ${PROJECT_BINARY_DIR}/lib/agrimap/plugins)
include(GNUInstallDirs)
# Installed layout: the core libraries are private to agrimap (no SONAME versioning, no
# headers), so they live in lib/agrimap/ beside the plugins, not in the multiarch libdir.
# RUNPATHs are $ORIGIN-relative: bin/ -> ../lib/agrimap, libraries -> $ORIGIN, plugins -> ..
set(AGRIMAP_LIB_INSTALL_DIR lib/agrimap)
set(AGRIMAP_PLUGIN_INSTALL_DIR ${AGRIMAP_LIB_INSTALL_DIR}/plugins)
set(CMAKE_INSTALL_RPATH "$ORIGIN")

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(AgrimapDependencies)
include(AgrimapHelpers)

if(AGRIMAP_BUILD_TESTS)
  enable_testing()
endif()

add_subdirectory(core)
add_subdirectory(plugins)
add_subdirectory(app)
add_subdirectory(resources)
if(AGRIMAP_BUILD_TESTS)
  add_subdirectory(tests)
endif()
include(Packaging)
