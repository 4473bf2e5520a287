# The installed package (docs/embedding.md "The CMake package"): libraries and headers come from
# redplan_library(); here the umbrella target redplan::redplan, the public headers of
# include/redplan/, the executable, the data, and the package files under
# lib/cmake/redplan/ (config, version, targets, find modules for Gecode and GLPK).
include(CMakePackageConfigHelpers)
set(REDPLAN_DATA_DIR ${CMAKE_INSTALL_DATADIR}/redplan)
set(REDPLAN_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/redplan)

add_library(redplan_all INTERFACE)
target_link_libraries(redplan_all INTERFACE ${REDPLAN_UMBRELLA_LIBS})
set_target_properties(redplan_all PROPERTIES EXPORT_NAME redplan)
add_library(redplan::redplan ALIAS redplan_all)
install(TARGETS redplan_all EXPORT redplanTargets)

install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/redplan/ DESTINATION ${REDPLAN_INSTALL_INCLUDEDIR}
        FILES_MATCHING PATTERN "*.hpp")
install(TARGETS redplan RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/missions/orgmodels/ DESTINATION ${REDPLAN_DATA_DIR}/orgmodels)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/missions/tiny/ DESTINATION ${REDPLAN_DATA_DIR}/missions/tiny)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/missions/paper/ DESTINATION ${REDPLAN_DATA_DIR}/missions/paper)
if(EXISTS ${PROJECT_SOURCE_DIR}/share/minizinc)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/share/minizinc/redplan/ DESTINATION ${CMAKE_INSTALL_DATADIR}/minizinc/redplan)
endif()

install(EXPORT redplanTargets NAMESPACE redplan:: DESTINATION ${REDPLAN_CMAKE_DIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/redplanConfig.cmake.in
  ${PROJECT_BINARY_DIR}/redplanConfig.cmake
  INSTALL_DESTINATION ${REDPLAN_CMAKE_DIR}
  PATH_VARS REDPLAN_DATA_DIR CMAKE_INSTALL_BINDIR)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/redplanConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/redplanConfig.cmake ${PROJECT_BINARY_DIR}/redplanConfigVersion.cmake
  ${PROJECT_SOURCE_DIR}/cmake/FindGecode.cmake ${PROJECT_SOURCE_DIR}/cmake/FindGLPK.cmake
  DESTINATION ${REDPLAN_CMAKE_DIR})
