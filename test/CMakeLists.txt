# Tests mirror the source tree: test/<folder>/*_test.cpp form one doctest executable per folder,
# registered with CTest through doctest_discover_tests. Data paths come from test_paths.hpp.
include(doctest)
set(REDPLAN_CORPUS_DIR "${PROJECT_SOURCE_DIR}/../shared/corpus" CACHE PATH "upstream corpus (optional)")
configure_file(test_paths.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/test_paths.hpp @ONLY)

add_library(redplan_test_main STATIC test_main.cpp)
target_link_libraries(redplan_test_main PUBLIC doctest::doctest)
target_include_directories(redplan_test_main PUBLIC ${CMAKE_CURRENT_BINARY_DIR}/generated
  ${PROJECT_SOURCE_DIR})

# redplan_test_folder(<folder> <libs...>): test_<folder with _> from test/<folder>/*_test.cpp
function(redplan_test_folder folder)
  file(GLOB _tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp)
  if(NOT _tests)
    return()
  endif()
  string(REPLACE "/" "_" name ${folder})
  add_executable(test_${name} ${_tests})
  target_compile_options(test_${name} PRIVATE -Wall -Wextra)
  target_link_libraries(test_${name} PRIVATE redplan_test_main ${ARGN}
    fmt::fmt nlohmann_json::nlohmann_json)
  add_dependencies(test_${name} redplan)
  # Corpus tests exit 77 when ../shared/corpus is absent (test/corpus.hpp): ctest says "skipped".
  doctest_discover_tests(test_${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    PROPERTIES TIMEOUT 600 SKIP_RETURN_CODE 77 ENVIRONMENT REDPLAN_CTEST_SKIP_CODE=77)
endfunction()

redplan_test_folder(common       redplan_common)
redplan_test_folder(orgmodel     redplan_orgmodel tomlplusplus::tomlplusplus)
redplan_test_folder(cp/mission   redplan_mission pugixml::pugixml)
redplan_test_folder(cp/temporal  redplan_temporal)
redplan_test_folder(cp/plan      redplan_plan)
redplan_test_folder(cp/generator redplan_generator)
redplan_test_folder(flow         redplan_flow glpk::glpk)
redplan_test_folder(propagators  redplan_propagators)
redplan_test_folder(cp/model     redplan_model redplan_search redplan_generator)  # cost_bounds_test solves too; fleet_bounds_test generates
redplan_test_folder(search       redplan_search redplan_generator)
redplan_test_folder(sim          redplan_sim)
redplan_test_folder(app          redplan_search)
redplan_test_folder(api          redplan_api)
# The plan viewer tests decode the browser's screenshot (test/app/view_cli_test.cpp).
find_package(PNG REQUIRED)
target_link_libraries(test_app PRIVATE PNG::PNG)

# Layering: orgmodel/ and flow/ never include Gecode; no folder includes one to its right.
add_test(NAME layering COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/check-layering.sh
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

# MiniZinc route (test/fzn/run_fzn_tests.sh): native globals = decompositions; bad FlatZinc refused.
if(TARGET fzn-redplan)
  foreach(mode globals bad)
    add_test(NAME fzn_${mode} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/fzn/run_fzn_tests.sh ${mode}
      ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
    set_tests_properties(fzn_${mode} PROPERTIES TIMEOUT 300)
  endforeach()
endif()

# The installed package (test/embed/run_install_test.sh): install, build examples/embed with
# find_package(redplan), run it; the plan verifies and respects the example's side constraint.
add_test(NAME embed_install COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/embed/run_install_test.sh
  ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR} "${CMAKE_CXX_COMPILER_LAUNCHER}")
set_tests_properties(embed_install PROPERTIES TIMEOUT 600)
if(TARGET fzn-redplan)
  add_test(NAME fzn_export COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/fzn/run_export_tests.sh
    ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
  set_tests_properties(fzn_export PROPERTIES TIMEOUT 900)
endif()
