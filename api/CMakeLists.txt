# The contract: JSON Schemas, and the one place where JSON becomes C++
# structs (and results become JSON, CSV and tables). The CLI, the server and
# the presets all go through it.
add_library(flextune_api STATIC
  src/analysis_json.cpp
  src/comparison_json.cpp
  src/comparison_table.cpp
  src/degrees.cpp
  src/document.cpp
  src/identification_csv.cpp
  src/identification_json.cpp
  src/json_reader.cpp
  src/json_writer.cpp
  src/linear_model_json.cpp
  src/result_csv.cpp
  src/result_json.cpp
  src/robot_directory.cpp
  src/law_registry_json.cpp
  src/robot_json.cpp
  src/scenario_file.cpp
  src/scenario_json.cpp
  src/sensitivity_json.cpp
  src/series_columns.cpp
  src/shaper_json.cpp
  src/value_text.cpp
)
target_include_directories(flextune_api PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(flextune_api
  PUBLIC flextune_core nlohmann_json::nlohmann_json
  PRIVATE flextune_warnings)
flextune_precompile(flextune_api ${FLEXTUNE_PCH_API})
# Where the schema files live, for tests and tools that check documents.
set(FLEXTUNE_SCHEMA_DIR ${CMAKE_CURRENT_SOURCE_DIR}/schemas CACHE INTERNAL "JSON Schemas of the API")
