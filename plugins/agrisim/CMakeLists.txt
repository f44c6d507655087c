find_package(embree 3.13 REQUIRED)
agrimap_add_plugin(agrisim
  SOURCES plugin.cpp
  LIBRARY_SOURCES scene.cpp greenhouse.cpp lidar.cpp motion.cpp greenhouse_sim.cpp
                  greenhouse_pipeline.cpp
  LIBS embree
  TESTS scene_test.cpp greenhouse_test.cpp motion_test.cpp greenhouse_sim_test.cpp)
