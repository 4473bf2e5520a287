# The `redplan` executable: main.cpp plus one *_command.cpp per subcommand (self-registering).
file(GLOB _app_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(redplan ${_app_sources})
target_compile_options(redplan PRIVATE -Wall -Wextra)
target_link_libraries(redplan PRIVATE redplan_api redplan_sim redplan_search redplan_model redplan_generator redplan_plan redplan_temporal
  redplan_mission redplan_orgmodel redplan_flow redplan_common
  CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json
  tomlplusplus::tomlplusplus)  # bench campaign files
set_target_properties(redplan PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# The plan viewer's page (app/viewer/, docs/viewer.md) is built into the executable: `redplan view`
# reads no file at run time.
set(_viewer_files html=viewer.html css=viewer.css js=viewer.js)
set(_viewer_inputs)
set(_viewer_deps)
foreach(_pair IN LISTS _viewer_files)
  string(REPLACE "=" ";" _parts "${_pair}")
  list(GET _parts 0 _name)
  list(GET _parts 1 _file)
  list(APPEND _viewer_inputs "k${_name}=${CMAKE_CURRENT_SOURCE_DIR}/viewer/${_file}")
  list(APPEND _viewer_deps ${CMAKE_CURRENT_SOURCE_DIR}/viewer/${_file})
endforeach()
set(_viewer_cpp ${CMAKE_CURRENT_BINARY_DIR}/generated/viewer_assets.cpp)
string(REPLACE ";" "|" _viewer_inputs_arg "${_viewer_inputs}")  # a list cannot pass through -D
add_custom_command(OUTPUT ${_viewer_cpp}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${_viewer_cpp} -DNAMESPACE=redplan::app::viewer_assets
          "-DINPUTS=${_viewer_inputs_arg}" -P ${PROJECT_SOURCE_DIR}/cmake/embed_files.cmake
  DEPENDS ${_viewer_deps} ${PROJECT_SOURCE_DIR}/cmake/embed_files.cmake
  COMMENT "Embedding the plan viewer page" VERBATIM)
target_sources(redplan PRIVATE ${_viewer_cpp})
