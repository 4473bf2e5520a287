# SPDX-License-Identifier: BSD-3-Clause
# libFuzzer targets (mission reader, OWL reader), built with clang in a separate sub-build
# (fuzz/clang/) while the project itself uses the default compiler, and registered as ctest tests
# that fuzz for 60 s each with the bundled missions/models and the corpus as seeds. A crash, an
# ASan/UBSan report or an input taking longer than 10 s fails the test.
include(ExternalProject)
find_program(REDPLAN_CLANGXX NAMES clang++ clang++-16 clang++-15 clang++-14)
if(NOT REDPLAN_CLANGXX)
  message(WARNING "REDPLAN_FUZZ: clang++ not found; fuzz targets are not built")
  return()
endif()

set(_fuzz_bin ${CMAKE_CURRENT_BINARY_DIR}/clang-build)
ExternalProject_Add(redplan_fuzzers
  SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/clang
  BINARY_DIR ${_fuzz_bin}
  CMAKE_ARGS -DCMAKE_CXX_COMPILER=${REDPLAN_CLANGXX} -DCMAKE_BUILD_TYPE=RelWithDebInfo
  BUILD_ALWAYS ON
  INSTALL_COMMAND ""
  BUILD_BYPRODUCTS ${_fuzz_bin}/fuzz_mission_reader ${_fuzz_bin}/fuzz_owl_reader)

set(_corpus ${PROJECT_SOURCE_DIR}/../shared/corpus)
set(_mission_seeds ${PROJECT_SOURCE_DIR}/missions)
set(_owl_seeds ${PROJECT_SOURCE_DIR}/missions/orgmodels)
if(EXISTS ${_corpus}/templ)
  list(APPEND _mission_seeds ${_corpus}/templ)
  list(APPEND _owl_seeds ${_corpus}/moreorg ${_corpus}/templ/test/data/solution_simulation/organization_model)
endif()

foreach(name mission_reader owl_reader)
  set(_work ${CMAKE_CURRENT_BINARY_DIR}/corpus_${name})
  file(MAKE_DIRECTORY ${_work})
  if(name STREQUAL "mission_reader")
    set(_seeds ${_mission_seeds})
  else()
    set(_seeds ${_owl_seeds})
  endif()
  add_test(NAME fuzz_${name}
    COMMAND ${_fuzz_bin}/fuzz_${name} -max_total_time=60 -timeout=10 -max_len=65536 -rss_limit_mb=2048
            -print_final_stats=1 ${_work} ${_seeds})
  set_tests_properties(fuzz_${name} PROPERTIES TIMEOUT 300 LABELS fuzz
    ENVIRONMENT "ASAN_OPTIONS=detect_leaks=1:abort_on_error=0;UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1")
endforeach()

# `make fuzz-long` (top-level Makefile) / `cmake --build build --target fuzz-long`: each fuzzer
# for at least 1 000 000 executions (libFuzzer -runs), same seeds and limits as the 60 s tests,
# not part of `make test`. The corpus directories above collect what the runs find.
set(_fuzz_long_cmds)
foreach(name mission_reader owl_reader)
  if(name STREQUAL "mission_reader")
    set(_seeds ${_mission_seeds})
  else()
    set(_seeds ${_owl_seeds})
  endif()
  list(APPEND _fuzz_long_cmds
    COMMAND ${CMAKE_COMMAND} -E echo "fuzz-long: fuzz_${name}, 1000000 runs"
    COMMAND ${CMAKE_COMMAND} -E env "ASAN_OPTIONS=detect_leaks=1:abort_on_error=0"
            "UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1"
            ${_fuzz_bin}/fuzz_${name} -runs=1000000 -timeout=10 -max_len=65536 -rss_limit_mb=2048
            -print_final_stats=1 ${CMAKE_CURRENT_BINARY_DIR}/corpus_${name} ${_seeds})
endforeach()
add_custom_target(fuzz-long ${_fuzz_long_cmds} DEPENDS redplan_fuzzers USES_TERMINAL
  COMMENT "fuzzing each reader for 1 000 000 executions")
