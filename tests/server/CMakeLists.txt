# Tests of the HTTP server: handlers as plain functions, the real server on a
# free 127.0.0.1 port with a Beast client, and the flextune binary under
# kill -9 for crash safety of the presets.
add_executable(flextune_server_tests
  ${PROJECT_SOURCE_DIR}/tests/api/schema_validator.cpp  # the api suite's JSON Schema checker
  http_client.cpp
  live_client.cpp
  server_process.cpp
  test_handlers.cpp
  test_host_check.cpp
  test_http_conformance.cpp
  test_identification.cpp
  test_live_protocol.cpp
  test_live_server.cpp
  test_live_sessions.cpp
  test_parts.cpp
  test_preset_limits.cpp
  test_process.cpp
  test_analysis.cpp
  test_sensitivity.cpp
  test_shapers.cpp
  test_static_versions.cpp
  test_support.cpp
)
target_link_libraries(flextune_server_tests PRIVATE flextune_server flextune_warnings GTest::gtest_main)
flextune_precompile(flextune_server_tests ${FLEXTUNE_PCH_SERVER} <gtest/gtest.h>)
target_compile_definitions(flextune_server_tests PRIVATE
  FLEXTUNE_PRESET_DIR="${PROJECT_SOURCE_DIR}/presets"
  FLEXTUNE_WEB_DIR="${PROJECT_SOURCE_DIR}/web"
  FLEXTUNE_DOCS_DIR="${PROJECT_SOURCE_DIR}/docs"
  FLEXTUNE_SCHEMA_DIR="${PROJECT_SOURCE_DIR}/api/schemas"
  FLEXTUNE_BINARY="$<TARGET_FILE:flextune>")
add_dependencies(flextune_server_tests flextune)
# Test names get a "server." prefix so `ctest -R server` selects this suite.
gtest_discover_tests(flextune_server_tests TEST_PREFIX "server." DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)

# api/openapi.yaml: linted by Redocly CLI (pinned in tools/openapi, installed
# by scripts/setup with npm ci), and every example checked against its schema.
set(FLEXTUNE_OPENAPI_TOOLS ${PROJECT_SOURCE_DIR}/tools/openapi)
find_program(FLEXTUNE_NODE node REQUIRED)
add_test(NAME openapi.lint
         COMMAND ${FLEXTUNE_OPENAPI_TOOLS}/node_modules/.bin/redocly lint --format stylish
                 ${PROJECT_SOURCE_DIR}/api/openapi.yaml)
add_test(NAME openapi.examples_match_schemas
         COMMAND ${FLEXTUNE_NODE} ${FLEXTUNE_OPENAPI_TOOLS}/check-examples.mjs ${PROJECT_SOURCE_DIR}/api/openapi.yaml)
# No telemetry and no update check: tests never reach the network.
set_tests_properties(openapi.lint openapi.examples_match_schemas PROPERTIES
  TIMEOUT 120 ENVIRONMENT "REDOCLY_TELEMETRY=off;REDOCLY_SUPPRESS_UPDATE_NOTICE=true;CI=true")

# The scripting examples of api/examples (curl and Python) against a live server.
add_test(NAME examples.scripts_against_a_live_server
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_examples.sh $<TARGET_FILE:flextune> ${PROJECT_SOURCE_DIR}/api/examples)
set_tests_properties(examples.scripts_against_a_live_server PROPERTIES TIMEOUT 300)
