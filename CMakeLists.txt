# SPDX-License-Identifier: BSD-3-Clause
# redplan — planner for reconfigurable multi-robot missions.
# One static library per folder; the link graph is the dependency graph (docs/design/architecture.md):
#   common -> orgmodel -> cp/mission -> cp/temporal -> cp/plan -> cp/generator -> flow -> propagators -> cp/model -> search -> sim -> api -> app
# (sim/, the failure simulation, sits after search/ because it re-plans with search::solve)
cmake_minimum_required(VERSION 3.25)
project(redplan VERSION 0.1.0 LANGUAGES CXX)
add_compile_definitions(REDPLAN_VERSION="${PROJECT_VERSION}")

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(REDPLAN_FUZZ "Build the libFuzzer targets (needs clang)" ON)
option(REDPLAN_TESTS "Build the tests" ON)

include(cmake/dependencies.cmake)
include(cmake/redplan_library.cmake)

# Libraries in dependency order. A folder may only link what stands to its left.
# Third-party libraries are PRIVATE unless a public header exposes them.
redplan_library(redplan_common      common
  PRIVATE_DEPS fmt::fmt)
redplan_library(redplan_orgmodel    orgmodel     DEPS redplan_common
  PRIVATE_DEPS PkgConfig::raptor2 tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json fmt::fmt)
redplan_library(redplan_mission     cp/mission   DEPS redplan_orgmodel Eigen3::Eigen
  PRIVATE_DEPS pugixml::pugixml fmt::fmt)
redplan_library(redplan_temporal    cp/temporal  DEPS redplan_mission
  PRIVATE_DEPS fmt::fmt)
redplan_library(redplan_plan        cp/plan      DEPS redplan_temporal
  PRIVATE_DEPS nlohmann_json::nlohmann_json fmt::fmt pugixml::pugixml)
redplan_library(redplan_generator   cp/generator DEPS redplan_plan
  PRIVATE_DEPS fmt::fmt)
redplan_library(redplan_flow        flow         DEPS redplan_common
  PRIVATE_DEPS glpk::glpk fmt::fmt)
redplan_library(redplan_propagators propagators  DEPS redplan_flow redplan_temporal gecode::gecode
  PRIVATE_DEPS fmt::fmt)
redplan_library(redplan_model       cp/model     DEPS redplan_propagators redplan_plan gecode::gecode
  PRIVATE_DEPS fmt::fmt)
redplan_library(redplan_search      search       DEPS redplan_model gecode::gecode
  PRIVATE_DEPS fmt::fmt nlohmann_json::nlohmann_json tomlplusplus::tomlplusplus pugixml::pugixml)
redplan_library(redplan_sim         sim          DEPS redplan_search
  PRIVATE_DEPS fmt::fmt)

redplan_library(redplan_api         api          DEPS redplan_search gecode::gecode
  PRIVATE_DEPS fmt::fmt)
target_include_directories(redplan_api PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>)
set(REDPLAN_UMBRELLA_LIBS redplan_api)

add_subdirectory(app)
add_subdirectory(fzn)
include(cmake/install.cmake)
add_subdirectory(benchmarks)

if(REDPLAN_TESTS)
  enable_testing()
  add_subdirectory(test)
  if(REDPLAN_FUZZ AND EXISTS ${PROJECT_SOURCE_DIR}/fuzz/CMakeLists.txt)
    add_subdirectory(fuzz)
  endif()
endif()
