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
  doctest_discover_tests(test_${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    PROPERTIES TIMEOUT 600)
endfunction()

redplan_test_folder(common       redplan_common)
redplan_test_folder(orgmodel     redplan_orgmodel tomlplusplus::tomlplusplus)
redplan_test_folder(cp/mission   redplan_mission pugixml::pugixml)
redplan_test_folder(cp/temporal  redplan_temporal)
redplan_test_folder(cp/plan      redplan_plan)
redplan_test_folder(cp/generator redplan_generator)
redplan_test_folder(flow         redplan_flow glpk::glpk)
redplan_test_folder(propagators  redplan_propagators)
redplan_test_folder(cp/model     redplan_model)
redplan_test_folder(search       redplan_search redplan_generator)
redplan_test_folder(app          redplan_search)

# Layering: orgmodel/ and flow/ never include Gecode; no folder includes one to its right.
add_test(NAME layering COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/check-layering.sh
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
