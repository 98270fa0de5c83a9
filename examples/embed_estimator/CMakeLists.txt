# A program that embeds the gvins estimator, built against an installed gvins (README.md, "Use the estimator as a
# library"). A project of its own:
#   cmake -S examples/embed_estimator -B /tmp/embed -DCMAKE_PREFIX_PATH=<gvins install prefix>
#   cmake --build /tmp/embed && /tmp/embed/embed_estimator <dataset folder>
cmake_minimum_required(VERSION 3.25)
project(embed_estimator LANGUAGES CXX)

find_package(gvins 0.1 REQUIRED)

add_executable(embed_estimator main.cpp)
target_link_libraries(embed_estimator PRIVATE gvins::estimator)
