# SPDX-License-Identifier: BSD-3-Clause
# A separate clang build (configured by ../CMakeLists.txt through ExternalProject) of exactly the
# sources the fuzz targets need, instrumented with libFuzzer + AddressSanitizer. Kept apart from
# the main g++ build so that neither compiler's flags leak into the other.
cmake_minimum_required(VERSION 3.25)
project(redplan_fuzz LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../..)
find_package(PkgConfig REQUIRED)
pkg_check_modules(raptor2 REQUIRED IMPORTED_TARGET raptor2)
find_package(fmt REQUIRED)
find_package(pugixml REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json REQUIRED)

set(SAN -fsanitize=address,undefined -fno-omit-frame-pointer -g -O1)
file(GLOB _core CONFIGURE_DEPENDS ${ROOT}/common/*.cpp ${ROOT}/orgmodel/*.cpp ${ROOT}/cp/mission/*.cpp
  ${ROOT}/cp/temporal/*.cpp)
# The TOML reader may use C++20 features this clang lacks; the fuzz targets do not need it.
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)
try_compile(_toml_ok ${CMAKE_CURRENT_BINARY_DIR}/toml_probe SOURCES ${ROOT}/orgmodel/toml_io.cpp
  CMAKE_FLAGS -DINCLUDE_DIRECTORIES=${ROOT} CXX_STANDARD 20 LINK_LIBRARIES tomlplusplus::tomlplusplus fmt::fmt)
if(NOT _toml_ok)
  message(STATUS "orgmodel/toml_io.cpp does not compile with this clang; using fuzz/toml_io_fuzz_shim.cpp")
  list(FILTER _core EXCLUDE REGEX "orgmodel/toml_io\\.cpp$")
  list(APPEND _core ${ROOT}/fuzz/toml_io_fuzz_shim.cpp)
endif()
add_library(fuzz_core STATIC ${_core})
target_include_directories(fuzz_core PUBLIC ${ROOT})
target_compile_options(fuzz_core PUBLIC ${SAN} -fsanitize=fuzzer-no-link)
target_link_libraries(fuzz_core PUBLIC fmt::fmt pugixml::pugixml Eigen3::Eigen PkgConfig::raptor2
  tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json)

foreach(name mission_reader owl_reader)
  add_executable(fuzz_${name} ${ROOT}/fuzz/${name}_fuzz.cpp)
  target_compile_options(fuzz_${name} PRIVATE ${SAN} -fsanitize=fuzzer)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(fuzz_${name} PRIVATE fuzz_core)
endforeach()
