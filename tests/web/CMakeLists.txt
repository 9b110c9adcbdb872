# The dashboard's tests (web/): node --test unit tests of its non-DOM modules,
# and browser end-to-end tests driving Debian's chromium with playwright-core
# against a real `flextune serve` (tests/web/e2e). scripts/setup installs
# chromium, and runs npm ci here and in web/ (uPlot).
find_program(FLEXTUNE_NODE node REQUIRED)

add_test(NAME web.unit COMMAND ${FLEXTUNE_NODE} --test ${CMAKE_CURRENT_SOURCE_DIR}/unit/)
set_tests_properties(web.unit PROPERTIES TIMEOUT 60)

# One test per case, each under 60 s; screenshots go to the build folder.
set(flextune_web_cases first_screen samples_every tuning_preview charts_measure exports preset_roundtrip reconnect load_requests
    analysis_views linear_analysis law_list law_notch shaper_robustness move_profile map_law_parameter convergence_marks
    any_arm gravity_arm)
foreach(web_case IN LISTS flextune_web_cases)
  add_test(NAME web.e2e_${web_case}
           COMMAND ${FLEXTUNE_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/e2e/${web_case}.mjs
                   --flextune $<TARGET_FILE:flextune> --web-dir ${PROJECT_SOURCE_DIR}/web
                   --screenshots ${CMAKE_BINARY_DIR}/web-screenshots)
  # A browser and a server each: one at a time, so that the real-time runs
  # are not starved on a 2-core machine.
  set_tests_properties(web.e2e_${web_case} PROPERTIES TIMEOUT 90 RESOURCE_LOCK flextune_web_browser)
endforeach()
