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

# Gecode 6.2 and GLPK ship no CMake package on Debian: cmake/FindGecode.cmake and
# cmake/FindGLPK.cmake import them (installed with redplan's package for its consumers).
list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
find_package(Gecode 6.2 REQUIRED OPTIONAL_COMPONENTS flatzinc driver)
find_package(GLPK REQUIRED)
