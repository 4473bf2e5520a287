# fzn-redplan (docs/embedding.md, "MiniZinc"): Gecode's FlatZinc interpreter plus redplan's
# globals. Its own folder because it is the only part that needs Gecode's FlatZinc library
# (libgecodeflatzinc, libgecodedriver); redplan_fzn links only propagators/.
if(NOT TARGET gecode::flatzinc_all)
  message(STATUS "Gecode's FlatZinc library not found: fzn-redplan is not built")
  return()
endif()
add_library(redplan_fzn STATIC globals.cpp)
target_compile_options(redplan_fzn PRIVATE -Wall -Wextra)
target_link_libraries(redplan_fzn PUBLIC redplan_propagators gecode::flatzinc_all)
target_include_directories(redplan_fzn PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${REDPLAN_INSTALL_INCLUDEDIR}>)
set_target_properties(redplan_fzn PROPERTIES EXPORT_NAME fzn POSITION_INDEPENDENT_CODE ON)
add_library(redplan::fzn ALIAS redplan_fzn)

add_executable(fzn-redplan fzn_redplan.cpp)
target_compile_options(fzn-redplan PRIVATE -Wall -Wextra)
target_link_libraries(fzn-redplan PRIVATE redplan_fzn)
set_target_properties(fzn-redplan PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

install(TARGETS fzn-redplan RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# The solver configuration MiniZinc finds in share/minizinc/solvers: paths relative to it.
set(REDPLAN_MSC_EXECUTABLE "../../../${CMAKE_INSTALL_BINDIR}/fzn-redplan")
set(REDPLAN_MSC_MZNLIB "../redplan")
configure_file(${PROJECT_SOURCE_DIR}/share/minizinc/solvers/redplan.msc.in
  ${PROJECT_BINARY_DIR}/share/minizinc/solvers/redplan.msc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/share/minizinc/solvers/redplan.msc
  DESTINATION ${CMAKE_INSTALL_DATADIR}/minizinc/solvers)
# A build-tree configuration (absolute paths) for the tests: MZN_SOLVER_PATH=build/share/minizinc/solvers-build.
set(REDPLAN_MSC_EXECUTABLE "$<TARGET_FILE:fzn-redplan>")
set(REDPLAN_MSC_MZNLIB "${PROJECT_SOURCE_DIR}/share/minizinc/redplan")
configure_file(${PROJECT_SOURCE_DIR}/share/minizinc/solvers/redplan.msc.in
  ${PROJECT_BINARY_DIR}/share/minizinc/redplan.msc.build-in @ONLY)
file(GENERATE OUTPUT ${PROJECT_BINARY_DIR}/share/minizinc/solvers-build/redplan.msc
  INPUT ${PROJECT_BINARY_DIR}/share/minizinc/redplan.msc.build-in)
