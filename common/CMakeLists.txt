# gvins_common: the small shared base (time, rotations, Earth model, measurement types, file formats).
gvins_add_library(gvins_common ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gvins_common PUBLIC Eigen3::Eigen yaml-cpp)
