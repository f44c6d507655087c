# Metrics (trajectory, map, lane, ground filter): plain C++ on core/model types, no Qt, no VTK.
add_library(agrimap_eval SHARED
  statistics.cpp
  association.cpp
  alignment.cpp
  pairs.cpp
  trajectory.cpp
  relative_error.cpp
  crop_row.cpp
  grid_labels.cpp
  path_metrics.cpp
  ground_filter.cpp)
target_include_directories(agrimap_eval PUBLIC ${PROJECT_SOURCE_DIR}/core)
target_link_libraries(agrimap_eval PUBLIC agrimap_model)
agrimap_set_warnings(agrimap_eval)
install(TARGETS agrimap_eval LIBRARY DESTINATION ${AGRIMAP_LIB_INSTALL_DIR})

foreach(name statistics association alignment trajectory relative_error crop_row grid_labels
             path_metrics ground_filter)
  agrimap_add_test(eval_${name}_test SOURCES ${name}_test.cpp LIBS agrimap_eval)
endforeach()
