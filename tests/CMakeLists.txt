# Unit tests (GoogleTest, label "unit"), scenario tests (label "scenario") and benchmarks.
find_package(GTest REQUIRED)
include(GoogleTest)

# One test executable per library folder: tests/<area>/*.cpp -> gvins_<area>_tests.
function(gvins_add_unit_tests area)
  file(GLOB sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${area}/*.cpp")
  if(NOT sources)
    return()
  endif()
  add_executable(gvins_${area}_tests ${sources})
  target_link_libraries(gvins_${area}_tests PRIVATE ${ARGN} GTest::gtest GTest::gtest_main)
  target_compile_definitions(gvins_${area}_tests PRIVATE
    GVINS_SOURCE_DIR="${PROJECT_SOURCE_DIR}" GVINS_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
  gvins_target_defaults(gvins_${area}_tests)
  gtest_discover_tests(gvins_${area}_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
endfunction()

gvins_add_unit_tests(common gvins_common)
gvins_add_unit_tests(estimator gvins_estimator)
gvins_add_unit_tests(simulator gvins_simulator)
# Cross-module tests (simulator feeding the estimator, CLI tools) live here.
gvins_add_unit_tests(tools gvins_tools)

# GNSS/INS figures and benchmarks (est1): accuracy over simulator seeds, optimization timing.
add_executable(gvins_gins_figures bench/gins_figures.cpp)
target_link_libraries(gvins_gins_figures PRIVATE gvins_tools)
target_compile_definitions(gvins_gins_figures PRIVATE GVINS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gvins_target_defaults(gvins_gins_figures)
add_executable(gvins_gins_scenario_tests scenario/gins_scenario_test.cpp)
target_link_libraries(gvins_gins_scenario_tests PRIVATE gvins_tools GTest::gtest GTest::gtest_main)
target_compile_definitions(gvins_gins_scenario_tests PRIVATE GVINS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gvins_target_defaults(gvins_gins_scenario_tests)
gtest_discover_tests(gvins_gins_scenario_tests PROPERTIES LABELS scenario DISCOVERY_TIMEOUT 60)
find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(gvins_bench_gins bench/gins_bench.cpp)
  target_link_libraries(gvins_bench_gins PRIVATE gvins_tools benchmark::benchmark)
  target_compile_definitions(gvins_bench_gins PRIVATE GVINS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gvins_target_defaults(gvins_bench_gins)
endif()
