# gvins_simulator: synthetic world and sensors. SUNDIALS (CVODE), OSMesa/EGL, assimp, Eigen. Never the estimator.
find_package(SUNDIALS 6 REQUIRED COMPONENTS cvode nvecserial)
find_package(assimp REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
pkg_check_modules(GL REQUIRED IMPORTED_TARGET opengl)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs)

gvins_add_library(gvins_simulator ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gvins_simulator
  PUBLIC gvins_common
  PRIVATE SUNDIALS::cvode SUNDIALS::nvecserial assimp::assimp PkgConfig::OSMESA PkgConfig::EGL PkgConfig::GL
          ${OpenCV_LIBS})
target_include_directories(gvins_simulator SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
# The sensor pass's square roots take non-negative arguments only; without errno handling the compiler vectorizes
# them (sqrtps is the same IEEE square root as sqrtss: the frames do not change).
set_source_files_properties(src/render/sensor_pipeline.cpp PROPERTIES COMPILE_OPTIONS "-fno-math-errno")
