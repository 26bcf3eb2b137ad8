#include "ringgas/ode_integrator.hpp"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>

#include <Eigen/Dense>
#include <cmath>
#include <exception>
#include <string>
#include <utility>

#include "ringgas/fast_serial_vector.hpp"

namespace ringtwist::ringgas {

struct OdeIntegrator::Impl {
  OdeSystem* system = nullptr;
  SUNContext ctx = nullptr;
  void* cvode = nullptr;
  N_Vector y = nullptr, abstol = nullptr;
  SUNLinearSolver LS = nullptr;
  OdeStats extra;
  int n = 0;
  /// An exception thrown by the system inside a CVODE callback: CVODE is C, so it is caught
  /// there, CVODE is told to stop (an unrecoverable flag), and it is re-thrown once CVODE returns.
  std::exception_ptr pending;
  void* embedded = nullptr;  ///< EmbeddedSolver (owned by LS)
  ~Impl() {
    if (cvode) CVodeFree(&cvode);
    if (LS) SUNLinSolFree(LS);
    if (y) N_VDestroy(y);
    if (abstol) N_VDestroy(abstol);
    if (ctx) SUNContext_Free(&ctx);
  }
};

namespace {
int rhs_callback(realtype t, N_Vector y, N_Vector ydot, void* data) {
  auto* m = static_cast<OdeIntegrator::Impl*>(data);
  try {
    return m->system->rhs(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot)) ? 0 : 1;
  } catch (...) {
    m->pending = std::current_exception();
    return -1;
  }
}
int root_callback(realtype t, N_Vector y, realtype* g, void* data) {
  auto* m = static_cast<OdeIntegrator::Impl*>(data);
  try {
    // CVODE evaluates g at the end of every step (t = its current time, y the step's
    // solution) before it looks for roots inside the step, and at interpolated points
    // during that search: the first are the system's step ends (OdeSystem::after_step).
    realtype t_now = 0.0;
    if (CVodeGetCurrentTime(m->cvode, &t_now) == CV_SUCCESS && t == t_now)
      m->system->after_step(t, N_VGetArrayPointer(y));
    m->system->roots(t, N_VGetArrayPointer(y), g);
    return 0;
  } catch (...) {
    m->pending = std::current_exception();
    return -1;
  }
}
// The Newton matrix M = I - gamma J, with J's quadrature columns zero:
//   M = [M_dd  0; M_qd  I]  (d: dynamic components, q: quadratures)
// is handled by a "matrix-embedded" linear solver that keeps only J_dd and J_qd and solves
// x_d = M_dd^-1 b_d, x_q = b_q + gamma J_qd x_d. (CVODE calls no setup for such a solver, so
// the solve prepares itself.) The small block is refactored whenever CVODE's gamma changed: an
// exact Newton matrix for the current step, at the cost of a tiny LU. J is a forward-difference
// Jacobian over the dynamic columns (increment sqrt(eps) max(|y_j|, 1/w_j), as CVODE's own),
// reused like CVODE does: recomputed after a restart, after a nonlinear convergence failure, or
// every kJacobianAge steps.
constexpr long kJacobianAge = 50;

struct EmbeddedSolver {
  OdeIntegrator::Impl* owner = nullptr;
  std::vector<int> dynamic, quadrature;
  Eigen::MatrixXd Jdd, Jqd;
  Eigen::PartialPivLU<Eigen::MatrixXd> lu;
  double gamma = 0.0;
  bool jacobian_stale = true;
  long steps_at_jacobian = 0, convfails_at_jacobian = 0;
  std::vector<double> y, f0, f1;
};

SUNLinearSolver_Type embedded_type(SUNLinearSolver) {
  return SUNLINEARSOLVER_MATRIX_EMBEDDED;
}
SUNLinearSolver_ID embedded_id(SUNLinearSolver) {
  return SUNLINEARSOLVER_CUSTOM;
}
int embedded_initialize(SUNLinearSolver) {
  return 0;
}

int embedded_prepare(EmbeddedSolver* e);
int embedded_solve(SUNLinearSolver S, SUNMatrix, N_Vector x, N_Vector rhs, realtype) {
  auto* e = static_cast<EmbeddedSolver*>(S->content);
  try {
    if (const int r = embedded_prepare(e); r != 0) return SUNLS_PACKAGE_FAIL_REC;
    const double* bv = N_VGetArrayPointer(rhs);
    double* xv = N_VGetArrayPointer(x);
    const int nd = static_cast<int>(e->dynamic.size()), nq = static_cast<int>(e->quadrature.size());
    Eigen::VectorXd bd(nd);
    for (int r = 0; r < nd; ++r) bd[r] = bv[e->dynamic[r]];
    const Eigen::VectorXd xd = e->lu.solve(bd);
    const Eigen::VectorXd jx = e->Jqd * xd;
    for (int r = 0; r < nd; ++r) xv[e->dynamic[r]] = xd[r];
    for (int r = 0; r < nq; ++r) xv[e->quadrature[r]] = bv[e->quadrature[r]] + e->gamma * jx[r];
    return 0;
  } catch (...) {
    e->owner->pending = std::current_exception();
    return SUNLS_PACKAGE_FAIL_UNREC;
  }
}
int embedded_free(SUNLinearSolver S) {
  if (!S) return 0;
  delete static_cast<EmbeddedSolver*>(S->content);
  S->content = nullptr;
  SUNLinSolFreeEmpty(S);
  return 0;
}

void check(int flag, const char* what) {
  if (flag < 0)
    throw OdeError(std::string("CVODE: ") + what + " failed (flag " + std::to_string(flag) + ")");
}
// CVODE's (and the SUNDIALS logger's) error output goes to our exceptions instead of stderr.
void quiet_errors(int, const char*, const char*, char*, void*) {}
}  // namespace

namespace {
int embedded_prepare(EmbeddedSolver* e) {
  OdeIntegrator::Impl& m = *e->owner;
  realtype gamma = 0;
  CVodeGetCurrentGamma(m.cvode, &gamma);
  long nst = 0, ncf = 0;
  CVodeGetNumSteps(m.cvode, &nst);
  CVodeGetNumNonlinSolvConvFails(m.cvode, &ncf);
  const bool new_jacobian = e->jacobian_stale || nst - e->steps_at_jacobian >= kJacobianAge ||
                            ncf != e->convfails_at_jacobian;
  if (!new_jacobian && gamma == e->gamma) return 0;  // the factor is current
  e->gamma = gamma;
  if (new_jacobian) {
    N_Vector ycur = nullptr;
    realtype t = 0;
    CVodeGetCurrentState(m.cvode, &ycur);
    CVodeGetCurrentTime(m.cvode, &t);
    const double* yv = N_VGetArrayPointer(ycur);
    e->y.assign(yv, yv + m.n);
    e->f0.resize(static_cast<std::size_t>(m.n));
    e->f1.resize(static_cast<std::size_t>(m.n));
    if (!m.system->rhs(t, e->y.data(), e->f0.data())) return 1;
    N_Vector ewt = N_VClone(ycur);
    CVodeGetErrWeights(m.cvode, ewt);
    const double* w = N_VGetArrayPointer(ewt);
    const int nd = static_cast<int>(e->dynamic.size()), nq = static_cast<int>(e->quadrature.size());
    e->Jdd.resize(nd, nd);
    e->Jqd.resize(nq, nd);
    const double eps = std::sqrt(2.2e-16);
    for (int c = 0; c < nd; ++c) {
      const int j = e->dynamic[c];
      const double inc = eps * std::max(std::abs(yv[j]), 1.0 / w[j]);
      e->y[j] = yv[j] + inc;
      const bool ok = m.system->rhs(t, e->y.data(), e->f1.data());
      e->y[j] = yv[j];
      if (!ok) {
        N_VDestroy(ewt);
        return 1;
      }
      for (int r = 0; r < nd; ++r)
        e->Jdd(r, c) = (e->f1[e->dynamic[r]] - e->f0[e->dynamic[r]]) / inc;
      for (int r = 0; r < nq; ++r)
        e->Jqd(r, c) = (e->f1[e->quadrature[r]] - e->f0[e->quadrature[r]]) / inc;
    }
    N_VDestroy(ewt);
    e->jacobian_stale = false;
    e->steps_at_jacobian = nst;
    e->convfails_at_jacobian = ncf;
  }
  e->lu.compute(Eigen::MatrixXd::Identity(e->Jdd.rows(), e->Jdd.cols()) - e->gamma * e->Jdd);
  const Eigen::VectorXd d = e->lu.matrixLU().diagonal().cwiseAbs();
  return d.allFinite() && d.minCoeff() > 0.0 ? 0 : 1;  // > 0: CVODE retries with a smaller step
}
}  // namespace

OdeIntegrator::OdeIntegrator(OdeSystem& system, const OdeOptions& o, double t0,
                             const std::vector<double>& y0)
    : impl_(std::make_unique<Impl>()), t_(t0), y_(y0) {
  Impl& m = *impl_;
  m.system = &system;
  m.n = system.size();
  if (static_cast<int>(y0.size()) != m.n) throw OdeError("initial state has the wrong size");
  if (static_cast<int>(o.absolute_tolerance.size()) != m.n)
    throw OdeError("absolute tolerances have the wrong size");
  check(SUNContext_Create(nullptr, &m.ctx), "SUNContext_Create");
  m.y = N_VNew_Serial(m.n, m.ctx);
  m.abstol = N_VNew_Serial(m.n, m.ctx);
  install_fast_serial_ops(m.y);  // CVODE's vectors are clones of these
  install_fast_serial_ops(m.abstol);
  for (int i = 0; i < m.n; ++i) {
    NV_Ith_S(m.y, i) = y0[i];
    NV_Ith_S(m.abstol, i) = o.absolute_tolerance[i];
  }
  m.cvode = CVodeCreate(CV_BDF, m.ctx);
  if (!m.cvode) throw OdeError("CVodeCreate failed");
  check(CVodeSetErrHandlerFn(m.cvode, quiet_errors, nullptr), "CVodeSetErrHandlerFn");
  check(CVodeInit(m.cvode, rhs_callback, t0, m.y), "CVodeInit");
  check(CVodeSetUserData(m.cvode, &m), "CVodeSetUserData");
  check(CVodeSVtolerances(m.cvode, o.relative_tolerance, m.abstol), "CVodeSVtolerances");
  std::vector<char> quadrature(static_cast<std::size_t>(m.n), 0);
  for (int q : system.quadrature_components())
    if (q >= 0 && q < m.n) quadrature[q] = 1;
  {
    auto* e = new EmbeddedSolver;
    e->owner = &m;
    for (int i = 0; i < m.n; ++i) (quadrature[i] ? e->quadrature : e->dynamic).push_back(i);
    m.LS = SUNLinSolNewEmpty(m.ctx);
    m.LS->content = e;
    m.LS->ops->gettype = embedded_type;
    m.LS->ops->getid = embedded_id;
    m.LS->ops->initialize = embedded_initialize;
    m.LS->ops->solve = embedded_solve;
    m.LS->ops->free = embedded_free;
    m.embedded = e;
  }
  check(CVodeSetLinearSolver(m.cvode, m.LS, nullptr), "CVodeSetLinearSolver");
  check(CVodeSetMaxNumSteps(m.cvode, o.max_steps_per_call), "CVodeSetMaxNumSteps");
  if (o.max_step > 0) check(CVodeSetMaxStep(m.cvode, o.max_step), "CVodeSetMaxStep");
  if (o.nonlinear_convergence > 0)
    check(CVodeSetNonlinConvCoef(m.cvode, o.nonlinear_convergence), "CVodeSetNonlinConvCoef");
  if (system.root_count() > 0)
    check(CVodeRootInit(m.cvode, system.root_count(), root_callback), "CVodeRootInit");
  system.on_restart(t0, y0.data());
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
  static_cast<EmbeddedSolver*>(m.embedded)->jacobian_stale = true;  // counters restart at 0
  ++m.extra.restarts;
  t_ = t;
  y_ = y;
  m.system->on_restart(t, y.data());
  if (t_stop_ > t)
    check(CVodeSetStopTime(m.cvode, t_stop_), "CVodeSetStopTime");  // ReInit clears it
}

void OdeIntegrator::set_stop_time(double t_stop) {
  t_stop_ = t_stop;
  check(CVodeSetStopTime(impl_->cvode, t_stop), "CVodeSetStopTime");
}

const std::vector<double>& OdeIntegrator::advance_to(double t_out) {
  Impl& m = *impl_;
  std::vector<int> fired(static_cast<std::size_t>(std::max(1, m.system->root_count())));
  int guard = 0;
  while (t_ < t_out) {
    realtype t_reached = t_;
    const int flag = CVode(m.cvode, t_out, m.y, &t_reached, CV_NORMAL);
    if (m.pending) std::rethrow_exception(std::exchange(m.pending, nullptr));
    if (flag < 0)
      throw OdeError("CVODE could not integrate past t = " + std::to_string(t_reached) +
                     " s (flag " + std::to_string(flag) + "); try a smaller tolerance or step");
    t_ = t_reached;
    for (int i = 0; i < m.n; ++i) y_[i] = NV_Ith_S(m.y, i);
    if (flag == CV_ROOT_RETURN) {
      check(CVodeGetRootInfo(m.cvode, fired.data()), "CVodeGetRootInfo");
      ++m.extra.events;
      if (m.system->on_roots(t_, y_, fired)) reset(t_, y_);
      if (++guard > 100000)
        throw OdeError("more than 100000 events in one output interval (chattering)");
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
