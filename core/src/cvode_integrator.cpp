#include "flextune/cvode_integrator.hpp"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <cstdlib>
#include <stdexcept>
#include <utility>
#include <vector>

namespace flextune {

// Every SUNDIALS object is owned here and freed in reverse order of creation.
struct CvodeIntegrator::Handles {
  SUNContext context = nullptr;
  N_Vector y = nullptr;
  N_Vector dense = nullptr;  // interpolation output
  SUNMatrix matrix = nullptr;
  SUNLinearSolver solver = nullptr;
  void* cvode = nullptr;
  std::string last_message;

  ~Handles() {
    if (cvode) CVodeFree(&cvode);
    if (solver) SUNLinSolFree(solver);
    if (matrix) SUNMatDestroy(matrix);
    if (dense) N_VDestroy(dense);
    if (y) N_VDestroy(y);
    if (context) SUNContext_Free(&context);
  }
};

namespace {

int rhs_trampoline(sunrealtype t, N_Vector y, N_Vector ydot, void* user) {
  auto* system = static_cast<OdeSystem*>(user);
  const auto n = static_cast<size_t>(system->size);
  try {
    return system->rhs(t, {N_VGetArrayPointer(y), n}, {N_VGetArrayPointer(ydot), n});
  } catch (...) {
    return -1;  // never let an exception cross the C boundary
  }
}

int jacobian_trampoline(sunrealtype t, N_Vector y, N_Vector /*fy*/, SUNMatrix jac, void* user, N_Vector,
                        N_Vector, N_Vector) {
  auto* system = static_cast<OdeSystem*>(user);
  const int n = system->size;
  thread_local std::vector<double> buffer;
  buffer.assign(static_cast<size_t>(n * n), 0.0);
  int status = 0;
  try {
    status = system->jacobian(t, {N_VGetArrayPointer(y), static_cast<size_t>(n)}, buffer);
  } catch (...) {
    return -1;
  }
  if (status != 0) return status;
  for (int r = 0; r < n; ++r) {
    for (int c = 0; c < n; ++c) SM_ELEMENT_D(jac, r, c) = buffer[static_cast<size_t>(r * n + c)];
  }
  return 0;
}

int switching_trampoline(sunrealtype t, N_Vector y, sunrealtype* g, void* user) {
  auto* system = static_cast<OdeSystem*>(user);
  try {
    return system->switching(t, {N_VGetArrayPointer(y), static_cast<size_t>(system->size)},
                             {g, static_cast<size_t>(system->switching_functions)});
  } catch (...) {
    return -1;
  }
}

void silent_error_handler(int /*code*/, const char* /*module*/, const char* /*function*/, char* message,
                          void* user) {
  // CVODE would print to stderr; keep the message for the caller instead.
  *static_cast<std::string*>(user) = message ? message : "";
}

/// CVODE's name for a return flag. CVodeGetReturnFlagName returns a string
/// malloc'd for the caller, which must free it (AddressSanitizer found the leak).
std::string flag_name(int flag) {
  char* name = CVodeGetReturnFlagName(flag);
  std::string text = name ? name : "unknown flag " + std::to_string(flag);
  std::free(name);
  return text;
}

void check(int flag, const char* what) {
  if (flag < 0) throw std::runtime_error(std::string("CVODE set-up failed in ") + what);
}

}  // namespace

CvodeIntegrator::CvodeIntegrator(OdeSystem system, std::span<const double> y0, double t0,
                                 const CvodeSettings& settings)
    : handles_(std::make_unique<Handles>()),
      system_(std::move(system)),
      t_(t0),
      max_steps_per_call_(settings.max_steps_per_call) {
  const auto n = static_cast<sunindextype>(system_.size);
  auto& h = *handles_;
  check(SUNContext_Create(nullptr, &h.context), "SUNContext_Create");
  h.y = N_VNew_Serial(n, h.context);
  h.dense = N_VNew_Serial(n, h.context);
  if (!h.y || !h.dense) throw std::runtime_error("CVODE: cannot allocate the state vector");
  for (sunindextype i = 0; i < n; ++i) NV_Ith_S(h.y, i) = y0[static_cast<size_t>(i)];
  h.cvode = CVodeCreate(CV_BDF, h.context);
  if (!h.cvode) throw std::runtime_error("CVODE: CVodeCreate failed");
  check(CVodeSetErrHandlerFn(h.cvode, silent_error_handler, &h.last_message), "CVodeSetErrHandlerFn");
  check(CVodeInit(h.cvode, rhs_trampoline, t0, h.y), "CVodeInit");
  check(CVodeSetUserData(h.cvode, &system_), "CVodeSetUserData");
  check(CVodeSStolerances(h.cvode, settings.relative_tolerance, settings.absolute_tolerance), "CVodeSStolerances");
  h.matrix = SUNDenseMatrix(n, n, h.context);
  h.solver = SUNLinSol_Dense(h.y, h.matrix, h.context);
  if (!h.matrix || !h.solver) throw std::runtime_error("CVODE: cannot allocate the dense linear solver");
  check(CVodeSetLinearSolver(h.cvode, h.solver, h.matrix), "CVodeSetLinearSolver");
  if (system_.jacobian) check(CVodeSetJacFn(h.cvode, jacobian_trampoline), "CVodeSetJacFn");
  if (system_.switching && system_.switching_functions > 0) {
    check(CVodeRootInit(h.cvode, system_.switching_functions, switching_trampoline), "CVodeRootInit");
  }
  check(CVodeSetMaxNumSteps(h.cvode, settings.max_steps_per_call), "CVodeSetMaxNumSteps");
  if (settings.max_step_s > 0) check(CVodeSetMaxStep(h.cvode, settings.max_step_s), "CVodeSetMaxStep");
  // A diverging run makes many error-test failures; let CVODE report it rather than loop.
  check(CVodeSetMaxErrTestFails(h.cvode, 20), "CVodeSetMaxErrTestFails");
  check(CVodeSetMaxConvFails(h.cvode, 20), "CVodeSetMaxConvFails");
}

CvodeIntegrator::~CvodeIntegrator() = default;

bool CvodeIntegrator::set_stop_time(double t_stop) {
  if (CVodeSetStopTime(handles_->cvode, t_stop) < 0) {
    error_ = "CVODE: stop time " + std::to_string(t_stop) + " is behind the integrator";
    return false;
  }
  return true;
}

int CvodeIntegrator::call_cvode(double t_out, int task) {
  auto& h = *handles_;
  double t_reached = t_;
  const int flag = CVode(h.cvode, t_out, h.y, &t_reached, task);
  t_ = t_reached;
  if (flag < 0) error_ = "CVODE: " + flag_name(flag) + (h.last_message.empty() ? "" : " (" + h.last_message + ")");
  return flag;
}

bool CvodeIntegrator::advance(double t_out, double t_stop) {
  if (!set_stop_time(t_stop)) return false;
  // A kink (root of a switching function) ends a call early: restart the
  // history there and go on. The caps guard against a state that sits on a
  // switching surface and would make no progress: each call may take
  // max_steps_per_call steps, and so may all of them together.
  const long steps_before = current_stats().steps;
  for (int kinks = 0; kinks < 10000; ++kinks) {
    const int flag = call_cvode(t_out, CV_NORMAL);
    if (flag < 0) return false;
    if (flag != CV_ROOT_RETURN) return true;
    if (current_stats().steps - steps_before > max_steps_per_call_) {
      error_ = "CVODE: CV_TOO_MUCH_WORK (more than " + std::to_string(max_steps_per_call_) + " steps across " +
               std::to_string(kinks + 1) + " kinks towards t = " + std::to_string(t_out) + ")";
      return false;
    }
    reinitialise();
    if (!set_stop_time(t_stop)) return false;
  }
  error_ = "CVODE: more than 10000 kinks in one output interval";
  return false;
}

bool CvodeIntegrator::step(double t_stop) {
  return set_stop_time(t_stop) && call_cvode(t_stop, CV_ONE_STEP) >= 0;
}

bool CvodeIntegrator::interpolate(double t, std::span<double> y) const {
  if (CVodeGetDky(handles_->cvode, t, 0, handles_->dense) < 0) return false;
  for (size_t i = 0; i < y.size(); ++i) y[i] = NV_Ith_S(handles_->dense, static_cast<sunindextype>(i));
  return true;
}

void CvodeIntegrator::reinitialise() {
  // CVodeReInit zeroes CVODE's counters: keep the totals.
  const IntegratorStats now = current_stats();
  before_restarts_ = now;
  ++before_restarts_.restarts;
  check(CVodeReInit(handles_->cvode, t_, handles_->y), "CVodeReInit");
}

void CvodeIntegrator::reinitialise(std::span<const double> y) {
  for (size_t i = 0; i < y.size(); ++i) NV_Ith_S(handles_->y, static_cast<sunindextype>(i)) = y[i];
  reinitialise();
}

std::span<const double> CvodeIntegrator::state() const {
  return {N_VGetArrayPointer(handles_->y), static_cast<size_t>(system_.size)};
}

IntegratorStats CvodeIntegrator::stats() const { return current_stats(); }

IntegratorStats CvodeIntegrator::current_stats() const {
  IntegratorStats s;
  CVodeGetNumSteps(handles_->cvode, &s.steps);
  CVodeGetNumRhsEvals(handles_->cvode, &s.rhs_evaluations);
  CVodeGetNumJacEvals(handles_->cvode, &s.jacobian_evaluations);
  CVodeGetNumErrTestFails(handles_->cvode, &s.error_test_failures);
  CVodeGetNumNonlinSolvConvFails(handles_->cvode, &s.nonlinear_convergence_failures);
  s.steps += before_restarts_.steps;
  s.rhs_evaluations += before_restarts_.rhs_evaluations;
  s.jacobian_evaluations += before_restarts_.jacobian_evaluations;
  s.error_test_failures += before_restarts_.error_test_failures;
  s.nonlinear_convergence_failures += before_restarts_.nonlinear_convergence_failures;
  s.restarts = before_restarts_.restarts;
  return s;
}

}  // namespace flextune
