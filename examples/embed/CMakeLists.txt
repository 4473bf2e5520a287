# examples/embed: a program of its own built against an installed redplan (docs/embedding.md).
#   cmake -S examples/embed -B build-embed -DCMAKE_PREFIX_PATH=<redplan prefix>
cmake_minimum_required(VERSION 3.25)
project(redplan_embed_example LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(redplan 0.1 REQUIRED)

add_executable(embed_example embed_example.cpp)
target_link_libraries(embed_example PRIVATE redplan::redplan)
# Where the installed package keeps its organisation models and bundled missions.
target_compile_definitions(embed_example PRIVATE
  REDPLAN_ORGMODEL_DIR="${redplan_ORGMODEL_DIR}" REDPLAN_DATA_DIR="${redplan_DATA_DIR}")
