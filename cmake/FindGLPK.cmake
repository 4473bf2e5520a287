# FindGLPK: the GNU Linear Programming Kit (Debian's libglpk-dev has no CMake package).
# Shipped with redplan's package: its static flow library needs GLPK at the consumer's link.
# Defines glpk::glpk, GLPK_FOUND, GLPK_INCLUDE_DIR, GLPK_LIBRARY.
include(FindPackageHandleStandardArgs)
find_path(GLPK_INCLUDE_DIR glpk.h)
find_library(GLPK_LIBRARY NAMES glpk)
find_package_handle_standard_args(GLPK REQUIRED_VARS GLPK_INCLUDE_DIR GLPK_LIBRARY)
if(GLPK_FOUND AND NOT TARGET glpk::glpk)
  add_library(glpk::glpk UNKNOWN IMPORTED)
  set_target_properties(glpk::glpk PROPERTIES
    IMPORTED_LOCATION "${GLPK_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${GLPK_INCLUDE_DIR}"
    INTERFACE_SYSTEM_INCLUDE_DIRECTORIES "${GLPK_INCLUDE_DIR}")
endif()
mark_as_advanced(GLPK_INCLUDE_DIR GLPK_LIBRARY)
