# Identification (issue 7): the Butterworth filter against known answers,
# the fits on exact data, and round trips from the measurement generator
# back to the parameters that generated the data.
add_executable(flextune_identification_tests
  test_butterworth.cpp
  test_fits.cpp
  test_round_trip.cpp
)
target_include_directories(flextune_identification_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/core)
target_link_libraries(flextune_identification_tests PRIVATE flextune_core flextune_warnings GTest::gtest_main)
# Test names get an "identification." prefix so `ctest -R identification` selects this suite.
gtest_discover_tests(flextune_identification_tests TEST_PREFIX "identification." DISCOVERY_TIMEOUT 60)

# The CLI on the committed example files (docs/identification).
if(TARGET flextune)
  add_test(NAME identification.cli_examples
           COMMAND ${CMAKE_COMMAND} -DFLEXTUNE=$<TARGET_FILE:flextune> -DDOCS=${PROJECT_SOURCE_DIR}/docs/identification
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli_examples -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_examples.cmake)
  set_tests_properties(identification.cli_examples PROPERTIES TIMEOUT 120)
endif()
