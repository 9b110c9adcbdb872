# The simulation engine: no I/O, no JSON.
add_library(flextune_core
  src/algebraic_loop.cpp
  src/motor_speed_feedback.cpp
  src/arm_model.cpp
  src/composite_controller.cpp
  src/controller.cpp
  src/convergence.cpp
  src/cvode_integrator.cpp
  src/difference_jacobian.cpp
  src/dynamics.cpp
  src/errors.cpp
  src/feedforward_pd_controller.cpp
  src/fixed_step_integrator.cpp
  src/gains.cpp
  src/identification/butterworth.cpp
  src/identification/circle_fit.cpp
  src/identification/dynamic_identification.cpp
  src/identification/geometric_identification.cpp
  src/identification/least_squares.cpp
  src/identification/measurement_generator.cpp
  src/identification/modal_identification.cpp
  src/identification/plane_fit.cpp
  src/input_shaper.cpp
  src/joint_inverse.cpp
  src/kdl_chain_arm.cpp
  src/kinematics.cpp
  src/law_registry.cpp
  src/linearization.cpp
  src/loop_response.cpp
  src/mbc_controller.cpp
  src/metrics.cpp
  src/modal.cpp
  src/notch_filter.cpp
  src/planar_newton_euler.cpp
  src/plant.cpp
  src/prepared_law.cpp
  src/prepared_run.cpp
  src/rigid_controller.cpp
  src/robot.cpp
  src/run_control.cpp
  src/sample_rows.cpp
  src/scenario.cpp
  src/sampled_integration.cpp
  src/stability_map.cpp
  src/series_decimation.cpp
  src/shaper_robustness.cpp
  src/simulation.cpp
  src/stability_search.cpp
  src/sweep.cpp
  src/torque_feedback_controller.cpp
  src/flatness_controller.cpp
  src/rigid_torque_derivatives.cpp
  src/trajectory.cpp
)
target_include_directories(flextune_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(flextune_core
  PUBLIC Eigen3::Eigen
  PRIVATE Boost::headers Threads::Threads
  PRIVATE ${orocos_kdl_LIBRARIES} urdfdom::urdfdom_model
  PRIVATE SUNDIALS::cvode_shared SUNDIALS::nvecserial_shared SUNDIALS::sunmatrixdense_shared
          SUNDIALS::sunlinsoldense_shared flextune_warnings)
flextune_precompile(flextune_core ${FLEXTUNE_PCH_CORE})
