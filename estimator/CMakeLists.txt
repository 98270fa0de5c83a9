# gvins_estimator: the navigation system. Eigen, Ceres, OpenCV, yaml-cpp. Never the simulator, no GL.
# Installed with gvins_common (cmake/GvinsInstall.cmake); the package config repeats these find_package calls.
find_package(Ceres 2.1 REQUIRED)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc video calib3d features2d)
gvins_add_library(gvins_estimator ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gvins_estimator PUBLIC gvins_common Ceres::ceres ${OpenCV_LIBS})
# Debian's OpenCV targets carry no include directory. An installed gvins::estimator gets the consumer's
# OpenCV_INCLUDE_DIRS from the package config instead of this machine's path.
target_include_directories(gvins_estimator SYSTEM PUBLIC "$<BUILD_INTERFACE:${OpenCV_INCLUDE_DIRS}>")
