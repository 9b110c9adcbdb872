# The committed report docs/reproduction.md must be what `flextune reproduce`
# writes now: regenerate it (without plots) and compare byte for byte.
add_test(NAME reproduction.report_is_current
  COMMAND ${CMAKE_COMMAND}
    -DFLEXTUNE=$<TARGET_FILE:flextune>
    -DOUT=${CMAKE_CURRENT_BINARY_DIR}/report
    -DCOMMITTED=${PROJECT_SOURCE_DIR}/docs/reproduction.md
    -P ${CMAKE_CURRENT_SOURCE_DIR}/check_report_current.cmake)
set_tests_properties(reproduction.report_is_current PROPERTIES TIMEOUT 900)
