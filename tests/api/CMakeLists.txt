# Tests of the API layer: every validation message, round trips, results,
# and the agreement of the parser with the JSON Schemas.
add_executable(flextune_api_tests
  schema_validator.cpp
  test_document.cpp
  test_presets.cpp
  test_results.cpp
  test_robot_directory.cpp
  test_robot_json.cpp
  test_round_trip.cpp
  test_scenario_semantics.cpp
  test_scenario_structure.cpp
  test_schemas.cpp
  test_shaper_json.cpp
  test_robots_under_gravity.cpp
  test_urdf_robot.cpp
)
target_link_libraries(flextune_api_tests PRIVATE flextune_api flextune_warnings GTest::gtest_main)
flextune_precompile(flextune_api_tests ${FLEXTUNE_PCH_API} <gtest/gtest.h>)
target_compile_definitions(flextune_api_tests PRIVATE
  FLEXTUNE_SCHEMA_DIR="${PROJECT_SOURCE_DIR}/api/schemas"
  FLEXTUNE_PRESET_DIR="${PROJECT_SOURCE_DIR}/presets"
  FLEXTUNE_DOCS_DIR="${PROJECT_SOURCE_DIR}/docs")
# Test names get an "api." prefix so `ctest -R api` selects this suite.
gtest_discover_tests(flextune_api_tests TEST_PREFIX "api." DISCOVERY_TIMEOUT 60)
