# Load and faults against the real `flextune serve` (a child process on a
# free 127.0.0.1 port): concurrency, malformed HTTP, slow headers, bodies
# over the limit, abrupt disconnects, kill -9 and restart, the access token;
# and numerical faults through the api. Bounded in count and time; the
# figures they print are quoted in docs/reliability.md.
add_executable(flextune_fault_tests
  ${PROJECT_SOURCE_DIR}/tests/server/test_support.cpp  # the server suite's fixtures
  ${PROJECT_SOURCE_DIR}/tests/server/http_client.cpp
  ${PROJECT_SOURCE_DIR}/tests/server/live_client.cpp
  ${PROJECT_SOURCE_DIR}/tests/server/server_process.cpp
  connection.cpp
  fault_support.cpp
  test_concurrency.cpp
  test_connection_limits.cpp
  test_crash_restart.cpp
  test_disconnects.cpp
  test_exposure.cpp
  test_live_faults.cpp
  test_malformed_http.cpp
  test_numerical_faults.cpp
  test_preset_io.cpp
  test_request_bounds.cpp
  test_slow_clients.cpp
)
target_include_directories(flextune_fault_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/server)
target_link_libraries(flextune_fault_tests PRIVATE flextune_server flextune_warnings GTest::gtest_main)
flextune_precompile(flextune_fault_tests ${FLEXTUNE_PCH_SERVER} <gtest/gtest.h>)
target_compile_definitions(flextune_fault_tests PRIVATE
  FLEXTUNE_PRESET_DIR="${PROJECT_SOURCE_DIR}/presets"
  FLEXTUNE_WEB_DIR="${PROJECT_SOURCE_DIR}/web"
  FLEXTUNE_DOCS_DIR="${PROJECT_SOURCE_DIR}/docs"
  FLEXTUNE_BINARY="$<TARGET_FILE:flextune>")
add_dependencies(flextune_fault_tests flextune)
# "faults." prefix: `ctest -R faults` selects this suite.
gtest_discover_tests(flextune_fault_tests TEST_PREFIX "faults." DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
