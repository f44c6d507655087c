add_library(agrimap_eval SHARED eval.cpp)
target_include_directories(agrimap_eval PUBLIC ${PROJECT_SOURCE_DIR}/core)
target_link_libraries(agrimap_eval PUBLIC agrimap_model)
