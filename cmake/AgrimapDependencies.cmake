# Dependency lookup, once for the whole tree. See docs/TOOLCHAIN notes in the README:
# PCL must not see VTK (it would pull VTK's Qt5 module), and OpenCV is asked for components
# so highgui (Qt5) is never linked.
# rosbag_storage's CMake config runs Python scripts of Debian's ament packages: they need
# Debian's python3, not whichever python3 comes first on PATH.
if(NOT Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python used by ROS CMake configs")
endif()
find_package(Threads REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(XXHASH REQUIRED IMPORTED_TARGET libxxhash)
pkg_check_modules(LZ4 REQUIRED IMPORTED_TARGET liblz4)  # also needed by FLANN headers

set(CMAKE_DISABLE_FIND_PACKAGE_VTK TRUE)
find_package(PCL 1.13 REQUIRED COMPONENTS common io filters segmentation registration
             sample_consensus search kdtree features)
unset(CMAKE_DISABLE_FIND_PACKAGE_VTK)

if(AGRIMAP_BUILD_GUI)
  find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets OpenGL OpenGLWidgets Test
               LinguistTools)
  find_package(VTK 9.1 REQUIRED COMPONENTS CommonCore CommonDataModel CommonColor
               RenderingCore RenderingOpenGL2 RenderingFreeType RenderingAnnotation
               InteractionStyle InteractionWidgets FiltersSources FiltersGeneral)
else()
  find_package(Qt6 6.4 REQUIRED COMPONENTS Core)
endif()

if(AGRIMAP_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()
if(AGRIMAP_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()
