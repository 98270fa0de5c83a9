# gvins_simulator: synthetic world and sensors. SUNDIALS (CVODE), OSMesa/EGL, assimp, Eigen. Never the estimator.
gvins_add_library(gvins_simulator ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gvins_simulator PUBLIC gvins_common)
