# Benchmark programs: every benchmarks/*_bench.cpp becomes `build/bench_<name>`.
# They are built with the project but not run by `make test`; scripts in benchmarks/ run them
# and write CSV/JSON plus a markdown table into benchmarks/results/.
file(GLOB _benches CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
foreach(src ${_benches})
  get_filename_component(name ${src} NAME_WE)
  string(REGEX REPLACE "_bench$" "" name ${name})
  add_executable(bench_${name} ${src})
  target_compile_options(bench_${name} PRIVATE -Wall -Wextra)
  target_link_libraries(bench_${name} PRIVATE redplan_search redplan_model redplan_plan
    redplan_temporal redplan_mission redplan_orgmodel redplan_flow redplan_common
    fmt::fmt nlohmann_json::nlohmann_json)
  target_compile_definitions(bench_${name} PRIVATE
    REDPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}" REDPLAN_CORPUS_DIR="${PROJECT_SOURCE_DIR}/../shared/corpus")
  set_target_properties(bench_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
endforeach()
