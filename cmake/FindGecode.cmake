# FindGecode: Gecode 6.x, which Debian's libgecode-dev ships without a CMake package or a
# pkg-config file. Shipped with redplan's package (redplanConfig.cmake uses it) because imported
# targets of dependencies are not exported: every consumer has to find Gecode again.
#
# Components (default: the core ones redplan's libraries need): kernel support int set float
# minimodel search, plus driver and flatzinc on request (fzn-redplan).
# Defines, for every component found:
#   gecode::<component>  imported library with Gecode's include directory
#   gecode::gecode       interface target: the core components and Threads (redplan's link name)
#   gecode::flatzinc_all the FlatZinc interpreter with everything it needs (when requested)
# and Gecode_FOUND, Gecode_INCLUDE_DIR, Gecode_VERSION.
include(FindPackageHandleStandardArgs)
include(CMakeFindDependencyMacro)

set(_gecode_core kernel support int set float minimodel search)
set(_gecode_wanted ${_gecode_core})
foreach(c IN LISTS Gecode_FIND_COMPONENTS)
  if(NOT c IN_LIST _gecode_wanted)
    list(APPEND _gecode_wanted ${c})
  endif()
endforeach()

find_path(Gecode_INCLUDE_DIR gecode/kernel.hh)
if(Gecode_INCLUDE_DIR AND EXISTS "${Gecode_INCLUDE_DIR}/gecode/support/config.hpp")
  file(STRINGS "${Gecode_INCLUDE_DIR}/gecode/support/config.hpp" _gecode_version_line
       REGEX "^#define GECODE_VERSION \"[0-9.]+\"")
  string(REGEX REPLACE ".*\"([0-9.]+)\".*" "\\1" Gecode_VERSION "${_gecode_version_line}")
endif()

foreach(c IN LISTS _gecode_wanted)
  find_library(Gecode_${c}_LIBRARY NAMES gecode${c})
  if(Gecode_${c}_LIBRARY)
    set(Gecode_${c}_FOUND TRUE)
  endif()
endforeach()

find_package_handle_standard_args(Gecode
  REQUIRED_VARS Gecode_INCLUDE_DIR Gecode_kernel_LIBRARY
  VERSION_VAR Gecode_VERSION
  HANDLE_COMPONENTS)

if(Gecode_FOUND)
  find_package(Threads REQUIRED)
  foreach(c IN LISTS _gecode_wanted)
    if(Gecode_${c}_FOUND AND NOT TARGET gecode::${c})
      add_library(gecode::${c} UNKNOWN IMPORTED)
      set_target_properties(gecode::${c} PROPERTIES
        IMPORTED_LOCATION "${Gecode_${c}_LIBRARY}"
        INTERFACE_INCLUDE_DIRECTORIES "${Gecode_INCLUDE_DIR}"
        INTERFACE_SYSTEM_INCLUDE_DIRECTORIES "${Gecode_INCLUDE_DIR}")
    endif()
  endforeach()
  if(NOT TARGET gecode::gecode)
    add_library(gecode::gecode INTERFACE IMPORTED)
    foreach(c IN LISTS _gecode_core)
      if(TARGET gecode::${c})
        target_link_libraries(gecode::gecode INTERFACE gecode::${c})
      endif()
    endforeach()
    target_link_libraries(gecode::gecode INTERFACE Threads::Threads)
  endif()
  if(TARGET gecode::flatzinc AND TARGET gecode::driver AND NOT TARGET gecode::flatzinc_all)
    add_library(gecode::flatzinc_all INTERFACE IMPORTED)
    target_link_libraries(gecode::flatzinc_all INTERFACE gecode::flatzinc gecode::driver gecode::gecode)
  endif()
endif()
mark_as_advanced(Gecode_INCLUDE_DIR)
