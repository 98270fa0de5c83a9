cmake_minimum_required(VERSION 3.25)
project(gvins VERSION 0.1.0 LANGUAGES CXX)

# gvins: INS-centric GNSS-visual-inertial navigation (IC-GVINS method) and its simulation harness.
# Layout and dependency rules: doc/architecture.md. The estimator and the simulator never see each other;
# they meet in tools/ and tests/.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(GVINS_BUILD_TESTS "Build unit tests, scenario tests and benchmarks" ON)
option(GVINS_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

include(GNUInstallDirs)
include(cmake/GvinsTargetDefaults.cmake)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)

add_subdirectory(common)
add_subdirectory(estimator)
add_subdirectory(simulator)
add_subdirectory(tools)
include(cmake/GvinsInstall.cmake)

if(GVINS_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
