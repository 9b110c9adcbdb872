# Physics tests of the engine against known answers (GoogleTest).
add_executable(flextune_core_tests
  test_arm_model.cpp
  test_beyond_paper_laws.cpp
  test_controllers.cpp
  test_convergence.cpp
  test_divergence.cpp
  test_cvode.cpp
  test_difference_jacobian.cpp
  test_dynamics.cpp
  test_fixed_step.cpp
  test_flatness_law.cpp
  test_scheduled_shaper.cpp
  test_gains.cpp
  test_gravity.cpp
  test_kdl_chain_arm.cpp
  test_kdl_speed_jacobians.cpp
  test_kinematics.cpp
  test_laws_of_any_arm.cpp
  test_loop_acceptance.cpp
  test_motor_speed_feedback.cpp
  test_linearization.cpp
  test_loop_response.cpp
  test_metrics.cpp
  test_modal.cpp
  test_near_stability_boundary.cpp
  test_planar_newton_euler.cpp
  test_plant.cpp
  test_robot_of_any_arm.cpp
  test_scenario_of_any_arm.cpp
  test_run_bounds.cpp
  test_sample_rows.cpp
  test_search_with_poles.cpp
  test_shaper_robustness.cpp
  test_simulation.cpp
  test_stability_map.cpp
  test_sweep.cpp
  test_trajectory.cpp
  test_validation.cpp
)
target_link_libraries(flextune_core_tests PRIVATE flextune_core flextune_warnings GTest::gtest_main Boost::headers Threads::Threads)
flextune_precompile(flextune_core_tests ${FLEXTUNE_PCH_CORE} <gtest/gtest.h>)
target_compile_definitions(flextune_core_tests PRIVATE FLEXTUNE_PRESET_DIR="${PROJECT_SOURCE_DIR}/presets")
# Test names get a "core." prefix so `ctest -R core` selects this suite.
gtest_discover_tests(flextune_core_tests TEST_PREFIX "core." DISCOVERY_TIMEOUT 60)

# The fixed-step integrator against CVODE on the shipped presets (read
# through the API layer, so built only with it). The "core." prefix puts it
# in the core group.
if(TARGET flextune_api)
  add_executable(flextune_fixed_step_agreement_tests test_fixed_step_agreement.cpp)
  target_link_libraries(flextune_fixed_step_agreement_tests PRIVATE flextune_api flextune_core flextune_warnings
                        GTest::gtest_main)
  target_compile_definitions(flextune_fixed_step_agreement_tests PRIVATE
                             FLEXTUNE_PRESET_DIR="${PROJECT_SOURCE_DIR}/presets")
  gtest_discover_tests(flextune_fixed_step_agreement_tests TEST_PREFIX "core." DISCOVERY_TIMEOUT 60)
endif()
