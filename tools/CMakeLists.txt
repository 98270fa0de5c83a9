# tools/: the `gvins` command-line program. Mains are thin: parse, load, run, write.
# gvins_tools holds the subcommands (and the evaluation metrics) so tests can call them in-process.
gvins_add_library(gvins_tools ${CMAKE_CURRENT_SOURCE_DIR})
find_package(OpenCV 4 REQUIRED COMPONENTS imgcodecs)
target_link_libraries(gvins_tools PUBLIC gvins_common gvins_estimator gvins_simulator opencv_imgcodecs)
# The report scripts (tools/report/) in this source tree: where a build-tree gvins finds them (report_figures.h).
target_compile_definitions(gvins_tools PRIVATE GVINS_REPORT_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/report")

add_executable(gvins src/main.cpp)
target_link_libraries(gvins PRIVATE gvins_tools)
gvins_target_defaults(gvins)

# gvins_scene_gen: the deterministic generator of the shipped scenes (scenes/).
add_executable(gvins_scene_gen apps/scene_gen_main.cpp)
target_link_libraries(gvins_scene_gen PRIVATE gvins_tools)
gvins_target_defaults(gvins_scene_gen)
