# Maize-stalk semantic LOAM (the maize paper): piecewise ground filter, stalk segmentation,
# point-to-line odometry and mapping.
find_package(Ceres REQUIRED)
agrimap_add_plugin(maize_loam
  SOURCES plugin.cpp
  LIBRARY_SOURCES geometry_fit.cpp ground_filter.cpp kdtree.cpp dbscan.cpp stalks.cpp
                  registration.cpp tracker.cpp prior_stretch.cpp deskew.cpp map_products.cpp config.cpp pipelines.cpp
  LIBS Ceres::ceres
  TESTS ground_filter_test.cpp stalks_test.cpp registration_test.cpp param_rerun_test.cpp bad_input_test.cpp
        prior_stretch_test.cpp deskew_test.cpp
        maize_e2e_test.cpp)
if(TARGET maize_loam_maize_e2e_test)
  target_link_libraries(maize_loam_maize_e2e_test PRIVATE agrimap_agrisim)
endif()
