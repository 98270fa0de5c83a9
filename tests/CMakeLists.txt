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
# The camera tests compare against the former OpenCV sensor chain (reference_camera_pipeline.h).
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc)
target_include_directories(gvins_simulator_tests SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(gvins_simulator_tests PRIVATE ${OpenCV_LIBS})
# Cross-module tests (simulator feeding the estimator, CLI tools) live here.
gvins_add_unit_tests(tools gvins_tools)

# Benchmarks (Google Benchmark), one program per subject: tests/bench/bench_<subject>.cpp -> gvins_bench_<subject>.
# Speed is measured here, never by timed assertions in tests.
find_package(benchmark QUIET)
function(gvins_add_benchmark subject)
  if(NOT benchmark_FOUND)
    return()
  endif()
  add_executable(gvins_bench_${subject} bench/bench_${subject}.cpp)
  target_link_libraries(gvins_bench_${subject} PRIVATE ${ARGN} benchmark::benchmark)
  target_compile_definitions(gvins_bench_${subject} PRIVATE GVINS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gvins_target_defaults(gvins_bench_${subject})
endfunction()

gvins_add_benchmark(simulator gvins_simulator)   # 30 min of IMU + GNSS + odometer
gvins_add_benchmark(render gvins_simulator)      # fps per shipped scene (needs scenes/)
gvins_add_benchmark(frontend gvins_estimator)    # ms per frame at 1280x1024, by stage
gvins_add_benchmark(refiner gvins_estimator)     # affine track refinement, ms per frame of 200 features
gvins_add_benchmark(gins gvins_tools)            # ms per 30-node optimization, real-time factor of gvins run
gvins_add_benchmark(visual gvins_tools)          # camera modes: ms per visual optimization, estimator real-time factor

# Scenario tests (label "scenario"): simulated runs that must meet accuracy bounds derived from seed distributions.
add_executable(gvins_gins_scenario_tests scenario/gins_scenario_test.cpp scenario/route_equivalence_test.cpp)
target_link_libraries(gvins_gins_scenario_tests PRIVATE gvins_tools GTest::gtest GTest::gtest_main)
target_compile_definitions(gvins_gins_scenario_tests PRIVATE GVINS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gvins_target_defaults(gvins_gins_scenario_tests)
gtest_discover_tests(gvins_gins_scenario_tests PROPERTIES LABELS scenario DISCOVERY_TIMEOUT 60)

# IMU logs shaped like real ones (clock artefacts) through the GNSS/INS estimator, bounds from the clean run.
add_executable(gvins_clock_scenario_tests scenario/clock_artifacts_scenario_test.cpp)
target_link_libraries(gvins_clock_scenario_tests PRIVATE gvins_tools GTest::gtest GTest::gtest_main)
target_compile_definitions(gvins_clock_scenario_tests PRIVATE GVINS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gvins_target_defaults(gvins_clock_scenario_tests)
gtest_discover_tests(gvins_clock_scenario_tests PROPERTIES LABELS scenario DISCOVERY_TIMEOUT 60)

# Accuracy figures over simulator seeds (a program, not a test): gvins_gins_figures SCENARIO --seeds 1:10 ...
add_executable(gvins_gins_figures bench/gins_figures.cpp)
target_link_libraries(gvins_gins_figures PRIVATE gvins_tools)
target_compile_definitions(gvins_gins_figures PRIVATE GVINS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gvins_target_defaults(gvins_gins_figures)
# Wrong reprojection factors by the renderer's truth, and how many reach the final solve (a program, not a test).
add_executable(gvins_reprojection_truth_figures bench/reprojection_truth_figures.cpp)
target_link_libraries(gvins_reprojection_truth_figures PRIVATE gvins_tools)
gvins_target_defaults(gvins_reprojection_truth_figures)
add_executable(gvins_oracle_tracking_figures bench/oracle_tracking_figures.cpp)
target_link_libraries(gvins_oracle_tracking_figures PRIVATE gvins_tools)
gvins_target_defaults(gvins_oracle_tracking_figures)

# Stress cases of the scenario library (label "scenario"): each ci_ version against its stored distribution's bounds
# (scenarios/bounds/, doc/scenario_library.md); the rendered ones skip without GL.
add_executable(gvins_stress_scenario_tests scenario/stress_scenario_test.cpp)
target_link_libraries(gvins_stress_scenario_tests PRIVATE gvins_tools GTest::gtest GTest::gtest_main)
target_compile_definitions(gvins_stress_scenario_tests PRIVATE GVINS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gvins_target_defaults(gvins_stress_scenario_tests)
gtest_discover_tests(gvins_stress_scenario_tests PROPERTIES LABELS scenario DISCOVERY_TIMEOUT 60)

# Front-end figures on rendered scenarios (a program, not a test): gvins_frontend_figures SCENARIO [--out DIR] ...
add_executable(gvins_frontend_figures bench/frontend_figures.cpp)
target_link_libraries(gvins_frontend_figures PRIVATE gvins_tools)
target_compile_definitions(gvins_frontend_figures PRIVATE GVINS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gvins_target_defaults(gvins_frontend_figures)

# Front-end scenario tests (label "scenario"): rendered scenarios through GNSS/INS + the INS-aided front-end.
add_executable(gvins_frontend_scenario_tests scenario/frontend_scenario_test.cpp)
target_link_libraries(gvins_frontend_scenario_tests PRIVATE gvins_tools GTest::gtest GTest::gtest_main)
target_compile_definitions(gvins_frontend_scenario_tests PRIVATE GVINS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gvins_target_defaults(gvins_frontend_scenario_tests)
gtest_discover_tests(gvins_frontend_scenario_tests PROPERTIES LABELS scenario DISCOVERY_TIMEOUT 60)

# Camera-mode scenario tests (label "scenario"): modes gvins and vins on a rendered scenario.
add_executable(gvins_camera_scenario_tests scenario/camera_scenario_test.cpp scenario/camera_route_equivalence_test.cpp
               scenario/calibration_scenario_test.cpp scenario/noise_free_camera_test.cpp)
target_link_libraries(gvins_camera_scenario_tests PRIVATE gvins_tools GTest::gtest GTest::gtest_main)
target_compile_definitions(gvins_camera_scenario_tests PRIVATE GVINS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gvins_target_defaults(gvins_camera_scenario_tests)
gtest_discover_tests(gvins_camera_scenario_tests PROPERTIES LABELS scenario DISCOVERY_TIMEOUT 60)

# Monte Carlo studies through the real `gvins` program (label "scenario"): kill -9 and resume, crashed and hung
# workers (tests/scenario/montecarlo_study_test.cpp).
add_executable(gvins_montecarlo_scenario_tests scenario/montecarlo_study_test.cpp)
target_link_libraries(gvins_montecarlo_scenario_tests PRIVATE gvins_tools GTest::gtest GTest::gtest_main)
target_compile_definitions(gvins_montecarlo_scenario_tests PRIVATE GVINS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           GVINS_PROGRAM="$<TARGET_FILE:gvins>")
add_dependencies(gvins_montecarlo_scenario_tests gvins)
gvins_target_defaults(gvins_montecarlo_scenario_tests)
gtest_discover_tests(gvins_montecarlo_scenario_tests PROPERTIES LABELS scenario DISCOVERY_TIMEOUT 60)

# The Slurm engine against a real single-node Slurm that each test starts and stops (tools/slurm_local.sh; label
# "slurm"): a 4-seed study equals the local engine's bit for bit, resubmission, cancelled tasks, crashed seeds.
# Skipped with the reason where that Slurm cannot start (not root, slurm-wlm / munge missing).
add_executable(gvins_slurm_tests slurm/slurm_engine_test.cpp)
target_link_libraries(gvins_slurm_tests PRIVATE gvins_tools GTest::gtest GTest::gtest_main)
target_compile_definitions(gvins_slurm_tests PRIVATE GVINS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           GVINS_PROGRAM="$<TARGET_FILE:gvins>")
add_dependencies(gvins_slurm_tests gvins)
gvins_target_defaults(gvins_slurm_tests)
gtest_discover_tests(gvins_slurm_tests PROPERTIES LABELS slurm TIMEOUT 600 DISCOVERY_TIMEOUT 60)

# Report scenario tests (label "scenario"): the σ read-out leaves the estimate unchanged; the report of ci_gins seen in
# headless Chromium (skipped without chromium).
add_executable(gvins_report_scenario_tests scenario/report_sigma_test.cpp scenario/report_browser_test.cpp)
target_link_libraries(gvins_report_scenario_tests PRIVATE gvins_tools GTest::gtest GTest::gtest_main)
target_compile_definitions(gvins_report_scenario_tests PRIVATE GVINS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gvins_target_defaults(gvins_report_scenario_tests)
gtest_discover_tests(gvins_report_scenario_tests PROPERTIES LABELS scenario DISCOVERY_TIMEOUT 60)

# gvins.std through the real `gvins` program under three heap layouts (label "scenario"; a few seconds): identical
# files (the window's covariance, estimator/include/gvins/estimator/marginal_covariance.h).
add_test(NAME determinism.sigma_heap_layout
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/determinism/sigma_heap_layout_test.sh $<TARGET_FILE:gvins>
                 ${PROJECT_SOURCE_DIR}/scenarios/ci_outage.yaml ${CMAKE_CURRENT_BINARY_DIR}/sigma_heap_layout)
set_tests_properties(determinism.sigma_heap_layout PROPERTIES LABELS scenario TIMEOUT 300)

# The report's table reader (tools/report/run_figures.py): large tables decimated to a bounded envelope (label unit).
# Debian's python3, which has python3-matplotlib and python3-numpy (tools/setup_debian.sh), as report_figures.cpp.
add_test(NAME report.read_csv COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tools/report/test_read_csv.py)
set_tests_properties(report.read_csv PROPERTIES LABELS unit TIMEOUT 120)

# Fuzz targets of the readers (GVINS_FUZZ=ON with clang) and the replay of their corpus (label unit).
add_subdirectory(fuzz)

# Install test (label "install"): cmake --install of this build tree, examples/embed_estimator built against the
# installed package as a project of its own, and run on a short simulated dataset (tests/install/). Needs the gvins
# program and the installed libraries built. Not under GVINS_SANITIZE: installed instrumented static libraries would
# need the sanitizer runtime in every consumer (and the asan stage runs the unit tests only).
if(NOT GVINS_SANITIZE)
  add_test(NAME install.embed_estimator
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install/embed_estimator_test.sh ${CMAKE_COMMAND} ${PROJECT_SOURCE_DIR}
                   ${PROJECT_BINARY_DIR} ${CMAKE_INSTALL_LIBDIR} $<TARGET_FILE:gvins>
                   ${CMAKE_CURRENT_BINARY_DIR}/install_test ${CMAKE_CXX_COMPILER} ${CMAKE_GENERATOR}
                   "${CMAKE_CXX_COMPILER_LAUNCHER}")
  set_tests_properties(install.embed_estimator PROPERTIES LABELS install TIMEOUT 600)
endif()
