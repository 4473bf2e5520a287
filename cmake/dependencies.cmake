# Finds the Debian 12 packages (scripts/install-deps.sh installs them) and gives each an
# imported target, so folders link names, not flags.
find_package(PkgConfig REQUIRED)
pkg_check_modules(raptor2 REQUIRED IMPORTED_TARGET raptor2)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)
find_package(doctest REQUIRED)
find_package(pugixml REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)

# Gecode 6.2 ships no CMake package on Debian: import its libraries by hand.
find_path(GECODE_INCLUDE_DIR gecode/kernel.hh REQUIRED)
set(_gecode_libs)
foreach(part minimodel search set float int kernel support)
  find_library(GECODE_${part}_LIBRARY NAMES gecode${part} REQUIRED)
  list(APPEND _gecode_libs ${GECODE_${part}_LIBRARY})
endforeach()
add_library(gecode::gecode INTERFACE IMPORTED)
target_include_directories(gecode::gecode SYSTEM INTERFACE ${GECODE_INCLUDE_DIR})
target_link_libraries(gecode::gecode INTERFACE ${_gecode_libs} Threads::Threads)

# GLPK: plain library plus header; only flow/glpk_lp_solver.cpp includes it.
find_path(GLPK_INCLUDE_DIR glpk.h REQUIRED)
find_library(GLPK_LIBRARY NAMES glpk REQUIRED)
add_library(glpk::glpk INTERFACE IMPORTED)
target_include_directories(glpk::glpk SYSTEM INTERFACE ${GLPK_INCLUDE_DIR})
target_link_libraries(glpk::glpk INTERFACE ${GLPK_LIBRARY})
