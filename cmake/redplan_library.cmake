# redplan_library(<target> <folder> [DEPS targets...] [PRIVATE_DEPS targets...])
# A static library from every .cpp in <folder> (recursively, picked up at configure time).
# An empty folder yields an INTERFACE target so the graph stays complete while it grows.
# Every library is installed and exported as redplan::<name without redplan_> (redplan_model ->
# redplan::model), with the headers of its folder under include/redplan/<folder>/, so that
# installed headers include each other by the same "cp/model/..." paths as in the source tree.
include(GNUInstallDirs)
set(REDPLAN_INSTALL_INCLUDEDIR ${CMAKE_INSTALL_INCLUDEDIR}/redplan)

function(redplan_library target folder)
  cmake_parse_arguments(ARG "" "" "DEPS;PRIVATE_DEPS" ${ARGN})
  file(GLOB_RECURSE _sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/${folder}/*.cpp)
  # Installed: include/redplan for "cp/model/..." and include for "redplan/...". In the build tree
  # only the source root (include/ is added to redplan_api alone, so the other libraries keep
  # their compile lines and ccache entries).
  set(_includes $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                $<INSTALL_INTERFACE:${REDPLAN_INSTALL_INCLUDEDIR}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  if(_sources)
    add_library(${target} STATIC ${_sources})
    target_include_directories(${target} PUBLIC ${_includes})
    target_compile_options(${target} PRIVATE -Wall -Wextra)
    target_link_libraries(${target} PUBLIC ${ARG_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
    set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  else()
    add_library(${target} INTERFACE)
    target_include_directories(${target} INTERFACE ${_includes})
    target_link_libraries(${target} INTERFACE ${ARG_DEPS})
  endif()
  string(REGEX REPLACE "^redplan_" "" _export ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${_export})
  add_library(redplan::${_export} ALIAS ${target})
  install(TARGETS ${target} EXPORT redplanTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/${folder}/ DESTINATION ${REDPLAN_INSTALL_INCLUDEDIR}/${folder}
          FILES_MATCHING PATTERN "*.hpp")
endfunction()
