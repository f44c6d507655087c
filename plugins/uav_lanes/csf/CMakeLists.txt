# The Cloth Simulation Filter (Zhang et al. 2016): plain C++, no agrimap dependency.
add_library(agrimap_csf STATIC csf.cpp)
target_include_directories(agrimap_csf PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
set_target_properties(agrimap_csf PROPERTIES POSITION_INDEPENDENT_CODE ON)
agrimap_set_warnings(agrimap_csf)
agrimap_add_test(csf_test SOURCES csf_test.cpp LIBS agrimap_csf)
