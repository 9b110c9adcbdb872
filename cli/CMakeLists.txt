# The `flextune` command-line program.
add_subdirectory(reproduction)

add_executable(flextune
  analyze_command.cpp
  identify_command.cpp
  law_selection.cpp
  main.cpp
  modal_command.cpp
  preset_paths.cpp
  reproduce_command.cpp
  serve_command.cpp
  sensitivity_command.cpp
  simulate_command.cpp
)
target_compile_definitions(flextune PRIVATE FLEXTUNE_PRESETS_DIR="${PROJECT_SOURCE_DIR}/presets"
                                           FLEXTUNE_WEB_DIR="${PROJECT_SOURCE_DIR}/web"
                                           FLEXTUNE_DOCS_DIR="${PROJECT_SOURCE_DIR}/docs")
target_link_libraries(flextune PRIVATE flextune_api flextune_server flextune_reproduction CLI11::CLI11 flextune_warnings)
flextune_precompile(flextune ${FLEXTUNE_PCH_SERVER} <CLI/CLI.hpp>)
