# The linear analysis through the CLI (its engine tests are in tests/core).
add_test(NAME analysis.cli_analyze
         COMMAND ${CMAKE_COMMAND} -DFLEXTUNE=$<TARGET_FILE:flextune> -DPRESETS=${PROJECT_SOURCE_DIR}/presets
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_analyze.cmake)
set_tests_properties(analysis.cli_analyze PROPERTIES TIMEOUT 60)
# The modes of any arm through the CLI.
add_test(NAME analysis.cli_modal
         COMMAND ${CMAKE_COMMAND} -DFLEXTUNE=$<TARGET_FILE:flextune> -DROBOTS=${PROJECT_SOURCE_DIR}/presets/robots
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_modal.cmake)
set_tests_properties(analysis.cli_modal PROPERTIES TIMEOUT 60)
