# The `redplan` executable: main.cpp plus one *_command.cpp per subcommand (self-registering).
file(GLOB _app_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(redplan ${_app_sources})
target_compile_options(redplan PRIVATE -Wall -Wextra)
target_link_libraries(redplan PRIVATE redplan_search redplan_model redplan_generator redplan_plan redplan_temporal
  redplan_mission redplan_orgmodel redplan_flow redplan_common
  CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json
  tomlplusplus::tomlplusplus)  # bench campaign files
set_target_properties(redplan PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
