#include "ringgas/ode_integrator.hpp"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <cmath>
#include <string>

namespace ringtwist::ringgas {

struct OdeIntegrator::Impl {
  OdeSystem* system = nullptr;
  SUNContext ctx = nullptr;
  void* cvode = nullptr;
  N_Vector y = nullptr, abstol = nullptr;
  SUNMatrix A = nullptr;
  SUNLinearSolver LS = nullptr;
  OdeStats extra;
  int n = 0;
  ~Impl() {
    if (cvode) CVodeFree(&cvode);
    if (LS) SUNLinSolFree(LS);
    if (A) SUNMatDestroy(A);
    if (y) N_VDestroy(y);
    if (abstol) N_VDestroy(abstol);
    if (ctx) SUNContext_Free(&ctx);
  }
};

namespace {
int rhs_callback(realtype t, N_Vector y, N_Vector ydot, void* data) {
  auto* s = static_cast<OdeSystem*>(data);
  return s->rhs(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot)) ? 0 : 1;
}
int root_callback(realtype t, N_Vector y, realtype* g, void* data) {
  static_cast<OdeSystem*>(data)->roots(t, N_VGetArrayPointer(y), g);
  return 0;
}
void check(int flag, const char* what) {
  if (flag < 0) throw OdeError(std::string("CVODE: ") + what + " failed (flag " + std::to_string(flag) + ")");
}
// CVODE's (and the SUNDIALS logger's) error output goes to our exceptions instead of stderr.
void quiet_errors(int, const char*, const char*, char*, void*) {}
}  // namespace

OdeIntegrator::OdeIntegrator(OdeSystem& system, const OdeOptions& o, double t0, const std::vector<double>& y0)
    : impl_(std::make_unique<Impl>()), t_(t0), y_(y0) {
  Impl& m = *impl_;
  m.system = &system;
  m.n = system.size();
  if (static_cast<int>(y0.size()) != m.n) throw OdeError("initial state has the wrong size");
  if (static_cast<int>(o.absolute_tolerance.size()) != m.n) throw OdeError("absolute tolerances have the wrong size");
  check(SUNContext_Create(nullptr, &m.ctx), "SUNContext_Create");
  m.y = N_VNew_Serial(m.n, m.ctx);
  m.abstol = N_VNew_Serial(m.n, m.ctx);
  for (int i = 0; i < m.n; ++i) {
    NV_Ith_S(m.y, i) = y0[i];
    NV_Ith_S(m.abstol, i) = o.absolute_tolerance[i];
  }
  m.cvode = CVodeCreate(CV_BDF, m.ctx);
  if (!m.cvode) throw OdeError("CVodeCreate failed");
  check(CVodeSetErrHandlerFn(m.cvode, quiet_errors, nullptr), "CVodeSetErrHandlerFn");
  check(CVodeInit(m.cvode, rhs_callback, t0, m.y), "CVodeInit");
  check(CVodeSetUserData(m.cvode, &system), "CVodeSetUserData");
  check(CVodeSVtolerances(m.cvode, o.relative_tolerance, m.abstol), "CVodeSVtolerances");
  m.A = SUNDenseMatrix(m.n, m.n, m.ctx);
  m.LS = SUNLinSol_Dense(m.y, m.A, m.ctx);
  check(CVodeSetLinearSolver(m.cvode, m.LS, m.A), "CVodeSetLinearSolver");
  check(CVodeSetMaxNumSteps(m.cvode, o.max_steps_per_call), "CVodeSetMaxNumSteps");
  if (o.max_step > 0) check(CVodeSetMaxStep(m.cvode, o.max_step), "CVodeSetMaxStep");
  if (system.root_count() > 0) check(CVodeRootInit(m.cvode, system.root_count(), root_callback), "CVodeRootInit");
}

OdeIntegrator::~OdeIntegrator() = default;

void OdeIntegrator::reset(double t, const std::vector<double>& y) {
  Impl& m = *impl_;
  long v = 0;  // CVodeReInit zeroes CVODE's counters: keep the totals
  CVodeGetNumSteps(m.cvode, &v);
  m.extra.steps += v;
  CVodeGetNumRhsEvals(m.cvode, &v);
  m.extra.rhs_evaluations += v;
  for (int i = 0; i < m.n; ++i) NV_Ith_S(m.y, i) = y[i];
  check(CVodeReInit(m.cvode, t, m.y), "CVodeReInit");
  ++m.extra.restarts;
  t_ = t;
  y_ = y;
}

const std::vector<double>& OdeIntegrator::advance_to(double t_out) {
  Impl& m = *impl_;
  check(CVodeSetStopTime(m.cvode, t_out), "CVodeSetStopTime");
  std::vector<int> fired(static_cast<std::size_t>(std::max(1, m.system->root_count())));
  int guard = 0;
  while (t_ < t_out) {
    realtype t_reached = t_;
    const int flag = CVode(m.cvode, t_out, m.y, &t_reached, CV_NORMAL);
    if (flag < 0)
      throw OdeError("CVODE could not integrate past t = " + std::to_string(t_reached) + " s (flag " +
                     std::to_string(flag) + "); try a smaller tolerance or step");
    t_ = t_reached;
    for (int i = 0; i < m.n; ++i) y_[i] = NV_Ith_S(m.y, i);
    if (flag == CV_ROOT_RETURN) {
      check(CVodeGetRootInfo(m.cvode, fired.data()), "CVodeGetRootInfo");
      ++m.extra.events;
      if (m.system->on_roots(t_, y_, fired)) reset(t_, y_);
      if (++guard > 100000) throw OdeError("more than 100000 events in one output interval (chattering)");
    }
  }
  return y_;
}

OdeStats OdeIntegrator::stats() const {
  OdeStats s = impl_->extra;
  long v = 0;
  CVodeGetNumSteps(impl_->cvode, &v);
  s.steps += v;
  CVodeGetNumRhsEvals(impl_->cvode, &v);
  s.rhs_evaluations += v;
  return s;
}

}  // namespace ringtwist::ringgas
