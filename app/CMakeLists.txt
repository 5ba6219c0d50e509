find_package(nlohmann_json 3 REQUIRED)

# meshsmooth: the command-line tool; links core only.
if(MESHSMOOTH_BUILD_CLI)
  find_package(CLI11 CONFIG REQUIRED)

  # The parts of the CLI that tests exercise directly (progress line, JSON report).
  add_library(meshsmooth_cli_support STATIC cli/progress.cpp cli/json_report.cpp)
  target_include_directories(meshsmooth_cli_support PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(meshsmooth_cli_support PUBLIC meshsmooth_core nlohmann_json::nlohmann_json
                                               PRIVATE meshsmooth_warnings)

  file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
  list(REMOVE_ITEM cli_sources ${CMAKE_CURRENT_SOURCE_DIR}/cli/progress.cpp
       ${CMAKE_CURRENT_SOURCE_DIR}/cli/json_report.cpp)
  add_executable(meshsmooth ${cli_sources})
  target_link_libraries(meshsmooth PRIVATE meshsmooth_cli_support meshsmooth_generate meshsmooth_core CLI11::CLI11
                                           nlohmann_json::nlohmann_json meshsmooth_warnings)
  set_target_properties(meshsmooth PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
endif()

if(MESHSMOOTH_BUILD_STUDIO AND TARGET meshsmooth_render)
  # The editor's state and command path: no GL, so tests drive it without a window.
  set(studio_logic_sources
      ${CMAKE_CURRENT_SOURCE_DIR}/studio/commands.cpp ${CMAKE_CURRENT_SOURCE_DIR}/studio/document.cpp
      ${CMAKE_CURRENT_SOURCE_DIR}/studio/histogram.cpp ${CMAKE_CURRENT_SOURCE_DIR}/studio/history.cpp
      ${CMAKE_CURRENT_SOURCE_DIR}/studio/inspector.cpp ${CMAKE_CURRENT_SOURCE_DIR}/studio/recorder.cpp
      ${CMAKE_CURRENT_SOURCE_DIR}/studio/job_runner.cpp
      ${CMAKE_CURRENT_SOURCE_DIR}/studio/method_comparison.cpp
      ${CMAKE_CURRENT_SOURCE_DIR}/studio/picking.cpp ${CMAKE_CURRENT_SOURCE_DIR}/studio/script.cpp
      ${CMAKE_CURRENT_SOURCE_DIR}/studio/settings.cpp
      ${CMAKE_CURRENT_SOURCE_DIR}/studio/camera3d.cpp ${CMAKE_CURRENT_SOURCE_DIR}/studio/geometric_error.cpp)
  add_library(meshsmooth_studio_logic STATIC ${studio_logic_sources})
  target_include_directories(meshsmooth_studio_logic PUBLIC ${PROJECT_SOURCE_DIR})
  # meshsmooth_cli_support: `print stats` writes the statistics in the schema of `stats --json`.
  target_link_libraries(meshsmooth_studio_logic PUBLIC meshsmooth_render_cpu meshsmooth_core
                                                       meshsmooth_cli_support
                                                       nlohmann_json::nlohmann_json
                                                PRIVATE meshsmooth_warnings)

  file(GLOB studio_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/studio/*.cpp)
  list(REMOVE_ITEM studio_sources ${studio_logic_sources})
  add_executable(meshsmooth-studio ${studio_sources})
  target_link_libraries(meshsmooth-studio PRIVATE meshsmooth_studio_logic meshsmooth_render
                                                  meshsmooth_core nlohmann_json::nlohmann_json
                                                  meshsmooth_warnings)
  set_target_properties(meshsmooth-studio PROPERTIES RUNTIME_OUTPUT_DIRECTORY
                                                     ${PROJECT_BINARY_DIR}/bin)
endif()
