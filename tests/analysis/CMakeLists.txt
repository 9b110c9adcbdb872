# The linear analysis through the CLI (its engine tests are in tests/core).
add_test(NAME analysis.cli_analyze
         COMMAND ${CMAKE_COMMAND} -DFLEXTUNE=$<TARGET_FILE:flextune> -DPRESETS=${PROJECT_SOURCE_DIR}/presets
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_analyze.cmake)
set_tests_properties(analysis.cli_analyze PROPERTIES TIMEOUT 60)
