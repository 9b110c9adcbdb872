# Identification (issue 7): the Butterworth filter against known answers,
# the fits on exact data, and round trips from the measurement generator
# back to the parameters that generated the data.
add_executable(flextune_identification_tests
  test_butterworth.cpp
  test_fits.cpp
  test_refused_data.cpp
  test_dynamic_statistics.cpp
  test_round_trip.cpp
)
target_include_directories(flextune_identification_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/core)
target_link_libraries(flextune_identification_tests PRIVATE flextune_core flextune_warnings GTest::gtest_main)
flextune_precompile(flextune_identification_tests ${FLEXTUNE_PCH_CORE} <gtest/gtest.h>)
# Test names get an "identification." prefix so `ctest -R identification` selects this suite.
gtest_discover_tests(flextune_identification_tests TEST_PREFIX "identification." DISCOVERY_TIMEOUT 60)

# The CLI on the committed example files (docs/identification).
if(TARGET flextune)
  add_test(NAME identification.cli_examples
           COMMAND ${CMAKE_COMMAND} -DFLEXTUNE=$<TARGET_FILE:flextune> -DDOCS=${PROJECT_SOURCE_DIR}/docs/identification
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli_examples -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_examples.cmake)
  set_tests_properties(identification.cli_examples PROPERTIES TIMEOUT 120)
endif()

# The dashboard's identification page in a browser: Debian's chromium through
# tests/web's playwright-core (scripts/setup installs both); the script is
# self-contained otherwise. Screenshots: build/web-screenshots/identify-*.png.
if(TARGET flextune AND EXISTS ${PROJECT_SOURCE_DIR}/tests/web/package.json)
  find_program(FLEXTUNE_NODE node REQUIRED)
  add_test(NAME identification.web_page
           COMMAND ${FLEXTUNE_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/identify_page.mjs
                   --flextune $<TARGET_FILE:flextune> --web-dir ${PROJECT_SOURCE_DIR}/web
                   --screenshots ${CMAKE_BINARY_DIR}/web-screenshots --docs ${PROJECT_SOURCE_DIR}/docs/identification)
  set_tests_properties(identification.web_page PROPERTIES TIMEOUT 90 RESOURCE_LOCK flextune_web_browser)
endif()
