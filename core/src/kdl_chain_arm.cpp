#include "flextune/kdl_chain_arm.hpp"

#include <algorithm>
#include <array>
#include <deque>
#include <cmath>
#include <mutex>
#include <utility>
#include <vector>

#include <console_bridge/console.h>
#include <kdl/chain.hpp>
#include <kdl/chaindynparam.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <urdf_parser/urdf_parser.h>

#include "flextune/errors.hpp"

namespace flextune {
namespace {

/// Central-difference step in q (rad): A and c are sums of products of
/// sines and cosines, so truncation is about h^2 = 1e-12 of them and
/// rounding about 1e-16 / h = 1e-10.
constexpr double kAngleStep_rad = 1e-6;
/// Step of the inverse dynamics' time stencil (s): G(t + s) along the
/// reference's Taylor polynomial at s = +-h, +-2h. Its truncation is
/// h^4 G^(6) / 90 and its rounding about 1e-16 |G| / h^2 in G''.
constexpr double kTimeStep_s = 1e-3;

KDL::Vector to_kdl(const urdf::Vector3& v) { return {v.x, v.y, v.z}; }

KDL::Frame to_kdl(const urdf::Pose& p) {
  return {KDL::Rotation::Quaternion(p.rotation.x, p.rotation.y, p.rotation.z, p.rotation.w), to_kdl(p.position)};
}

/// URDF gives the rotational inertia about the centre of mass in the
/// inertial frame; KDL wants it in the link frame (kdl_parser's conversion).
KDL::RigidBodyInertia to_kdl(const urdf::Inertial& i, double mass_scale) {
  const KDL::Frame origin = to_kdl(i.origin);
  const KDL::RotationalInertia about_com(i.ixx, i.iyy, i.izz, i.ixy, i.ixz, i.iyz);
  const KDL::RigidBodyInertia rotated = origin.M * KDL::RigidBodyInertia(0, KDL::Vector::Zero(), about_com);
  return mass_scale * KDL::RigidBodyInertia(i.mass, origin.p, rotated.getRotationalInertia());
}

KDL::Joint to_kdl(const urdf::Joint& j) {
  const KDL::Frame origin = to_kdl(j.parent_to_joint_origin_transform);
  switch (j.type) {
    case urdf::Joint::REVOLUTE:
    case urdf::Joint::CONTINUOUS:
      return KDL::Joint(j.name, origin.p, origin.M * to_kdl(j.axis), KDL::Joint::RotAxis);
    case urdf::Joint::FIXED:
      return KDL::Joint(j.name, KDL::Joint::Fixed);
    default:
      throw ValidationError("urdf.joints." + j.name, "type " + std::to_string(static_cast<int>(j.type)),
                            "must be revolute, continuous or fixed (a flexible joint turns)");
  }
}

KDL::JntArray to_kdl(const JointVector& v) {
  KDL::JntArray a(static_cast<unsigned>(v.size()));
  a.data = v;
  return a;
}

/// One link of the chain as KDL wants it: the joint that carries it, the
/// frame from the joint's parent to the link (f_tip) and its inertia in the link's frame.
struct ChainLink {
  std::string name;
  KDL::Joint joint;
  KDL::Frame to_link;
  KDL::RigidBodyInertia inertia;
};

/// Each link behind a fixed joint folded into the link before it (its frame
/// the new tip, both inertias in that frame): KDL's solvers visit every
/// segment, and a URDF holds many fixed frames (the PUMA's DH frames and
/// tool halve its segments), which change no dynamics. A fixed link before
/// the first moving joint stays a segment of its own.
std::vector<ChainLink> fold_fixed_links(std::vector<ChainLink> links) {
  std::vector<ChainLink> folded;
  for (ChainLink& link : links) {
    if (link.joint.getType() == KDL::Joint::Fixed && !folded.empty()) {
      ChainLink& before = folded.back();
      // `before`'s inertia is in its old tip frame, which sits at to_link^-1 in the new one.
      before.inertia = link.to_link.Inverse() * before.inertia + link.inertia;
      before.to_link = before.to_link * link.to_link;
      continue;
    }
    folded.push_back(std::move(link));
  }
  return folded;
}

/// What urdfdom says while it parses (through console_bridge, which would
/// print it to stderr): kept for the refusal's message instead.
class ParserMessages final : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char* /*file*/, int /*line*/) override {
    if (level < console_bridge::CONSOLE_BRIDGE_LOG_WARN) return;
    if (!text_.empty()) text_ += "; ";
    text_ += text;
  }
  [[nodiscard]] const std::string& text() const { return text_; }

 private:
  std::string text_;
};

/// urdfdom's model of a document, parsed once per text: one run builds its
/// arms three times or more (the plant's, each law's model with its own
/// inertia error), and parsing the PUMA's URDF took as long as 40 of its
/// right-hand sides. The last four documents are kept (a model is read,
/// never changed, so threads share it). Throws ValidationError ("urdf") with
/// urdfdom's own words for a document it refuses.
urdf::ModelInterfaceSharedPtr parsed_urdf(const std::string& xml) {
  static std::mutex mutex;
  static std::deque<std::pair<std::string, urdf::ModelInterfaceSharedPtr>> recent;
  const std::lock_guard lock(mutex);
  for (const auto& [text, model] : recent) {
    if (text == xml) return model;
  }
  // console_bridge's handler is global: the mutex keeps one parse at a time, and FlexTune logs nothing else through it.
  ParserMessages messages;
  urdf::ModelInterfaceSharedPtr model;
  {
    // Restored however the parse ends: console_bridge must not keep a pointer to `messages`.
    struct Listening {
      explicit Listening(ParserMessages& m) { console_bridge::useOutputHandler(&m); }
      ~Listening() { console_bridge::restorePreviousOutputHandler(); }
      Listening(const Listening&) = delete;
      Listening& operator=(const Listening&) = delete;
    } listening(messages);
    model = urdf::parseURDF(xml);
  }
  if (!model) {
    const std::string said = messages.text().empty() ? "" : " (urdfdom: " + messages.text() + ")";
    throw ValidationError("urdf", "(the document)", "must be a URDF that urdfdom parses" + said);
  }
  recent.emplace_front(xml, model);
  if (recent.size() > 4) recent.pop_back();
  return model;
}

/// The chain from `base` to `tip`, each moving link a segment behind the joint that carries it.
KDL::Chain chain_of(const std::string& xml, const std::string& base, const std::string& tip, double mass_scale) {
  const urdf::ModelInterfaceSharedPtr model = parsed_urdf(xml);
  IssueCollector issues;
  if (!model->getLink(base)) issues.add("urdf.base_link", base, "must be a link of the URDF");
  const urdf::LinkConstSharedPtr tip_link = model->getLink(tip);
  if (!tip_link) issues.add("urdf.tip_link", tip, "must be a link of the URDF");
  issues.throw_if_any();
  std::vector<urdf::LinkConstSharedPtr> path;  // tip first
  for (urdf::LinkConstSharedPtr l = tip_link; l->name != base; l = l->getParent()) {
    if (!l->getParent()) throw ValidationError("urdf.base_link", base, "must be an ancestor of the tip link " + tip);
    path.push_back(l);
  }
  std::reverse(path.begin(), path.end());
  std::vector<ChainLink> links;
  for (const urdf::LinkConstSharedPtr& link : path) {
    const urdf::Joint& joint = *link->parent_joint;
    const KDL::RigidBodyInertia inertia =
        link->inertial ? to_kdl(*link->inertial, mass_scale) : KDL::RigidBodyInertia::Zero();
    links.push_back({link->name, to_kdl(joint), to_kdl(joint.parent_to_joint_origin_transform), inertia});
  }
  KDL::Chain chain;
  for (const ChainLink& link : fold_fixed_links(std::move(links))) {
    chain.addSegment(KDL::Segment(link.name, link.joint, link.to_link, link.inertia));
  }
  const auto joints = static_cast<int>(chain.getNrOfJoints());
  if (joints < 1 || joints > kMaxJoints) {
    throw ValidationError("urdf", std::to_string(joints) + " moving joints from " + base + " to " + tip,
                          "must be 1 to " + std::to_string(kMaxJoints));
  }
  return chain;
}

/// The last few answers of a pure function of one or two joint vectors, by
/// exact key. One right-hand side asks for the same pose's terms again and
/// again (a law's loop iterations all evaluate its model at one pose; the
/// Jacobian's columns that do not move a pose evaluate it again), and an
/// answer depends on its key alone, so a hit returns the very bits the call
/// would: no result depends on what was asked before, or by which thread.
template <class Value>
class RecentAnswers {
 public:
  template <class Compute>
  const Value& get(const JointVector& a, const JointVector& b, Compute&& compute) {
    for (Entry& e : entries_) {
      if (e.filled && e.a.size() == a.size() && e.b.size() == b.size() && e.a == a && e.b == b) return e.value;
    }
    Entry& e = entries_[next_];
    next_ = (next_ + 1) % entries_.size();
    e.value = compute();
    e.a = a;
    e.b = b;
    e.filled = true;
    return e.value;
  }

 private:
  struct Entry {
    bool filled = false;
    JointVector a, b;
    Value value;
  };
  /// Four: a run's plant and law ask at two or three poses per right-hand side.
  std::array<Entry, 4> entries_{};
  size_t next_ = 0;
};

/// c(q, dq) - g(q) = Gamma_q(dq, dq) at one pose q: the Coriolis and
/// centrifugal torques are a quadratic form in the speed, one symmetric
/// matrix per torque (N m s^2/rad^2), so that dc/d(dq) = 2 Gamma_q(dq, .)
/// costs a few hundred flops instead of 2n recursive Newton-Euler passes.
using CoriolisForm = std::array<JointMatrix, kMaxJoints>;

}  // namespace

/// KDL's solvers keep scratch space, so they are not reentrant: one mutex
/// keeps the arm safe to share between threads, as ArmModel promises.
struct KdlChainArm::Kdl {
  explicit Kdl(KDL::Chain c)
      : chain(std::move(c)),
        dynamics(chain, gravity()),
        inverse_dynamics(chain, gravity()),
        coriolis_only(chain, KDL::Vector::Zero()),
        positions(chain),
        jacobians(chain),
        q(chain.getNrOfJoints()),
        dq(chain.getNrOfJoints()),
        no_acceleration(chain.getNrOfJoints()),
        torque(chain.getNrOfJoints()),
        mass(chain.getNrOfJoints()),
        no_external_wrench(chain.getNrOfSegments(), KDL::Wrench::Zero()) {}
  static KDL::Vector gravity() { return {0, 0, -kGravity_m_per_s2}; }

  /// One recursive Newton-Euler pass at ddq = 0 with `solver` (under the mutex).
  JointVector bias_by(KDL::ChainIdSolver_RNE& solver, const JointVector& at_q, const JointVector& at_dq) {
    q.data = at_q;
    dq.data = at_dq;
    solver.CartToJnt(q, dq, no_acceleration, no_external_wrench, torque);
    return torque.data;
  }
  /// Gamma_q by polarisation of gravity-free passes: Gamma(e_j, e_j) = c0(e_j),
  /// Gamma(e_j, e_k) = (c0(e_j + e_k) - c0(e_j) - c0(e_k)) / 2; n (n + 1) / 2
  /// passes, each torque of the order of the inertias, so no cancellation
  /// against gravity.
  CoriolisForm coriolis_form(const JointVector& at_q) {
    const auto n = static_cast<int>(at_q.size());
    CoriolisForm form;
    for (int i = 0; i < n; ++i) form[static_cast<size_t>(i)] = JointMatrix::Zero(n, n);
    std::array<JointVector, kMaxJoints> diagonal;
    for (int j = 0; j < n; ++j) {
      diagonal[static_cast<size_t>(j)] = bias_by(coriolis_only, at_q, JointVector::Unit(n, j));
      for (int i = 0; i < n; ++i) form[static_cast<size_t>(i)](j, j) = diagonal[static_cast<size_t>(j)](i);
    }
    for (int j = 0; j < n; ++j) {
      for (int k = j + 1; k < n; ++k) {
        const JointVector mixed = (bias_by(coriolis_only, at_q, JointVector::Unit(n, j) + JointVector::Unit(n, k)) -
                                   diagonal[static_cast<size_t>(j)] - diagonal[static_cast<size_t>(k)]) / 2;
        for (int i = 0; i < n; ++i) form[static_cast<size_t>(i)](j, k) = form[static_cast<size_t>(i)](k, j) = mixed(i);
      }
    }
    return form;
  }

  KDL::Chain chain;
  std::mutex mutex;
  KDL::ChainDynParam dynamics;
  /// c(q, dq) + g(q) in one recursive Newton-Euler pass at ddq = 0 (ChainDynParam's
  /// JntToCoriolis and JntToGravity would take one pass each).
  KDL::ChainIdSolver_RNE inverse_dynamics;
  /// The same without gravity: Gamma_q's passes.
  KDL::ChainIdSolver_RNE coriolis_only;
  KDL::ChainFkSolverPos_recursive positions;
  KDL::ChainJntToJacSolver jacobians;
  // Scratch for the solvers' arguments (under the mutex): no allocation per call.
  KDL::JntArray q, dq, no_acceleration, torque;
  KDL::JntSpaceInertiaMatrix mass;
  KDL::Wrenches no_external_wrench;
  // Under the mutex too.
  RecentAnswers<JointMatrix> recent_mass;
  RecentAnswers<JointVector> recent_bias;
  RecentAnswers<CoriolisForm> recent_forms;
};

KdlChainArm::KdlChainArm(const std::string& urdf_xml, const std::string& base_link, const std::string& tip_link,
                         double mass_scale)
    : kdl_(std::make_unique<Kdl>(chain_of(urdf_xml, base_link, tip_link, mass_scale))),
      joints_(static_cast<int>(kdl_->chain.getNrOfJoints())) {
  // Planar when every moving joint turns about the base's z at q = 0: turns
  // about z keep the later axes along z, so the tip's z never changes.
  KDL::Frame before = KDL::Frame::Identity();
  for (unsigned s = 0; s < kdl_->chain.getNrOfSegments(); ++s) {
    const KDL::Segment& segment = kdl_->chain.getSegment(s);
    if (segment.getJoint().getType() != KDL::Joint::Fixed) {
      const KDL::Vector axis = before.M * segment.getJoint().JointAxis();
      if (std::hypot(axis.x(), axis.y()) > 1e-12 * axis.Norm()) spatial_ = true;
    }
    before = before * segment.pose(0.0);
  }
}

KdlChainArm::~KdlChainArm() = default;

JointMatrix KdlChainArm::mass_matrix(const JointVector& q) const {
  const std::lock_guard lock(kdl_->mutex);
  Kdl& k = *kdl_;
  return k.recent_mass.get(q, {}, [&] {
    k.q.data = q;
    k.dynamics.JntToMass(k.q, k.mass);
    return JointMatrix(k.mass.data);
  });
}

JointMatrix KdlChainArm::mass_matrix_derivative(const JointVector& q, int k) const {
  JointVector step = JointVector::Zero(joints_);
  step(k) = kAngleStep_rad;
  return (mass_matrix(q + step) - mass_matrix(q - step)) / (2 * kAngleStep_rad);
}

JointVector KdlChainArm::bias_torque(const JointVector& q, const JointVector& dq) const {
  const std::lock_guard lock(kdl_->mutex);
  Kdl& k = *kdl_;
  return k.recent_bias.get(q, dq, [&] { return k.bias_by(k.inverse_dynamics, q, dq); });
}

JointMatrix KdlChainArm::bias_torque_position_jacobian(const JointVector& q, const JointVector& dq) const {
  return central_differences(q, kAngleStep_rad, [&](const JointVector& at) { return bias_torque(at, dq); });
}

JointMatrix KdlChainArm::bias_torque_velocity_jacobian(const JointVector& q, const JointVector& dq) const {
  // Row i of d(dq' Gamma_i dq)/d(dq) is 2 (Gamma_i dq)'.
  const std::lock_guard lock(kdl_->mutex);
  Kdl& k = *kdl_;
  const CoriolisForm& form = k.recent_forms.get(q, {}, [&] { return k.coriolis_form(q); });
  JointMatrix jacobian(joints_, joints_);
  for (int i = 0; i < joints_; ++i) jacobian.row(i) = 2 * (form[static_cast<size_t>(i)] * dq).transpose();
  return jacobian;
}

JointMatrix KdlChainArm::newton_bias_torque_velocity_jacobian(const JointVector& q, const JointVector& dq) const {
  const JointVector on_grid = (q / kNewtonPoseGrid_rad).array().round() * kNewtonPoseGrid_rad;
  return bias_torque_velocity_jacobian(on_grid, dq);
}

Point3 KdlChainArm::tip_position(const JointVector& q) const {
  KDL::Frame tip;
  const std::lock_guard lock(kdl_->mutex);
  kdl_->positions.JntToCart(to_kdl(q), tip);
  return {tip.p.x(), tip.p.y(), tip.p.z()};
}

TipJacobian KdlChainArm::tip_jacobian(const JointVector& q) const {
  KDL::Jacobian j(static_cast<unsigned>(joints_));
  const std::lock_guard lock(kdl_->mutex);
  kdl_->jacobians.JntToJac(to_kdl(q), j);
  return j.data.topRows(3);  // KDL's rows: the tip's velocity, then its angular velocity
}

std::vector<Point3> KdlChainArm::joint_positions(const JointVector& q) const {
  std::vector<KDL::Frame> frames(kdl_->chain.getNrOfSegments());
  {
    const std::lock_guard lock(kdl_->mutex);
    kdl_->positions.JntToCart(to_kdl(q), frames);
  }
  // A moving joint's origin, in the frame its segment starts from (the
  // segment before's tip, the base for the first), is on its axis.
  const auto point = [](const KDL::Vector& p) { return Point3(p.x(), p.y(), p.z()); };
  std::vector<Point3> points;
  for (unsigned s = 0; s < kdl_->chain.getNrOfSegments(); ++s) {
    const KDL::Joint& joint = kdl_->chain.getSegment(s).getJoint();
    if (joint.getType() == KDL::Joint::Fixed) continue;
    const KDL::Frame root = s == 0 ? KDL::Frame::Identity() : frames[s - 1];
    points.push_back(point(root * joint.JointOrigin()));
  }
  points.push_back(point(frames.back().p));  // the tip
  return points;
}

RigidTorqueDerivatives KdlChainArm::inverse_dynamics_rates(const JointReference& r) const {
  // G(s) = A(q(s)) ddq(s) + c(q(s), dq(s)) + g(q(s)) along the reference's Taylor
  // polynomial of degree 4 about t; G' and G'' at s = 0 need no higher
  // derivative, so the polynomial's are exact there.
  const auto torque_at = [&](double s) {
    const JointVector q = r.q_rad + s * (r.dq_rad_per_s + s / 2 * (r.ddq_rad_per_s2 + s / 3 * (r.d3q_rad_per_s3 + s / 4 * r.d4q_rad_per_s4)));
    const JointVector dq = r.dq_rad_per_s + s * (r.ddq_rad_per_s2 + s / 2 * (r.d3q_rad_per_s3 + s / 3 * r.d4q_rad_per_s4));
    const JointVector ddq = r.ddq_rad_per_s2 + s * (r.d3q_rad_per_s3 + s / 2 * r.d4q_rad_per_s4);
    return JointVector(mass_matrix(q) * ddq + bias_torque(q, dq));
  };
  const double h = kTimeStep_s;
  const JointVector g0 = torque_at(0), gp1 = torque_at(h), gm1 = torque_at(-h), gp2 = torque_at(2 * h),
                    gm2 = torque_at(-2 * h);
  RigidTorqueDerivatives g;
  g.torque_N_m = g0;
  g.rate_N_m_per_s = (gm2 - 8 * gm1 + 8 * gp1 - gp2) / (12 * h);
  g.second_rate_N_m_per_s2 = (-gm2 + 16 * gm1 - 30 * g0 + 16 * gp1 - gp2) / (12 * h * h);
  return g;
}

JointVector KdlChainArm::gravity_torque(const JointVector& q) const {
  KDL::JntArray g(static_cast<unsigned>(joints_));
  const std::lock_guard lock(kdl_->mutex);
  kdl_->dynamics.JntToGravity(to_kdl(q), g);
  return g.data;
}

double KdlChainArm::potential_energy(const JointVector& q) const {
  std::vector<KDL::Frame> frames(kdl_->chain.getNrOfSegments());
  {
    const std::lock_guard lock(kdl_->mutex);
    kdl_->positions.JntToCart(to_kdl(q), frames);
  }
  // sum of m_i g z_i over the segments' centres of mass (J); the base is at z = 0.
  double energy = 0;
  for (unsigned s = 0; s < kdl_->chain.getNrOfSegments(); ++s) {
    const KDL::RigidBodyInertia& inertia = kdl_->chain.getSegment(s).getInertia();
    energy -= inertia.getMass() * KDL::dot(Kdl::gravity(), frames[s] * inertia.getCOG());
  }
  return energy;
}

}  // namespace flextune
