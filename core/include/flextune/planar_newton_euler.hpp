// The rigid inverse dynamics of a planar serial chain along a reference, with
// its first two time derivatives, exactly: the recursive Newton-Euler
// equations (Featherstone, "Rigid Body Dynamics Algorithms", 2008, ch. 5,
// written here for links turning about parallel vertical axes) evaluated on
// second-order Taylor jets in time. A jet carries (x, x', x''); sums,
// products, sines and cosines propagate it by the chain rule, so
//   G(t) = A(qd) ddqd + c(qd, dqd)   and   G'(t), G''(t)
// come out of one pass over the links, with q's jet (qd, dqd, ddqd), dq's
// (dqd, ddqd, d3qd) and ddq's (ddqd, d3qd, d4qd). It is independent of
// PlanarSerialArm's mass matrix and Christoffel symbols
// (tests/core/test_planar_newton_euler.cpp checks the two against each other,
// and against the two-link closed forms of rigid_torque_derivatives.hpp).
#pragma once

#include <span>

#include "flextune/arm_model.hpp"

namespace flextune {

/// G, G' and G'' (N m, N m/s, N m/s^2) of the chain `links` along `r`.
RigidTorqueDerivatives planar_inverse_dynamics_rates(std::span<const PlanarLink> links, const JointReference& r);

}  // namespace flextune
