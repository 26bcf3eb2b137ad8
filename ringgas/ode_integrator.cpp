#include "ringgas/ode_integrator.hpp"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <Eigen/Dense>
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
  std::vector<char> skip_column;
  std::vector<double> f0, f1, ywork;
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
  auto* s = static_cast<OdeIntegrator::Impl*>(data)->system;
  return s->rhs(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot)) ? 0 : 1;
}
int root_callback(realtype t, N_Vector y, realtype* g, void* data) {
  static_cast<OdeIntegrator::Impl*>(data)->system->roots(t, N_VGetArrayPointer(y), g);
  return 0;
}
// Dense finite-difference Jacobian (as CVODE's own: increment sqrt(eps) max(|y_j|, 1/w_j)),
// skipping the columns of quadrature components, which are zero.
int jacobian_callback(realtype t, N_Vector y, N_Vector fy, SUNMatrix J, void* data, N_Vector, N_Vector, N_Vector) {
  auto* m = static_cast<OdeIntegrator::Impl*>(data);
  const double* yv = N_VGetArrayPointer(y);
  const double* f = N_VGetArrayPointer(fy);
  m->ywork.assign(yv, yv + m->n);
  m->f1.resize(static_cast<std::size_t>(m->n));
  const double eps = std::sqrt(2.2e-16);
  N_Vector ewt = N_VClone(y);
  CVodeGetErrWeights(m->cvode, ewt);
  const double* w = N_VGetArrayPointer(ewt);
  for (int j = 0; j < m->n; ++j) {
    double* col = SUNDenseMatrix_Column(J, j);
    if (m->skip_column[j]) {
      for (int i = 0; i < m->n; ++i) col[i] = 0.0;
      continue;
    }
    const double inc = eps * std::max(std::abs(yv[j]), 1.0 / w[j]);
    m->ywork[j] = yv[j] + inc;
    if (!m->system->rhs(t, m->ywork.data(), m->f1.data())) { N_VDestroy(ewt); return 1; }
    for (int i = 0; i < m->n; ++i) col[i] = (m->f1[i] - f[i]) / inc;
    m->ywork[j] = yv[j];
  }
  N_VDestroy(ewt);
  return 0;
}

// Newton matrix M = I - gamma J where the quadrature columns of J are zero:
//   M = [M_dd  0; M_qd  I]  (d: dynamic components, q: quadratures)
// so M x = b is solved with an LU of the small block M_dd and one product:
//   x_d = M_dd^-1 b_d,  x_q = b_q - M_qd x_d.
struct BlockSolver {
  std::vector<int> dynamic, quadrature;
  Eigen::PartialPivLU<Eigen::MatrixXd> lu;
  Eigen::MatrixXd Mqd;
};

SUNLinearSolver_Type block_type(SUNLinearSolver) { return SUNLINEARSOLVER_DIRECT; }
SUNLinearSolver_ID block_id(SUNLinearSolver) { return SUNLINEARSOLVER_CUSTOM; }
int block_initialize(SUNLinearSolver) { return 0; }
int block_setup(SUNLinearSolver S, SUNMatrix A) {
  auto* b = static_cast<BlockSolver*>(S->content);
  const int nd = static_cast<int>(b->dynamic.size()), nq = static_cast<int>(b->quadrature.size());
  Eigen::MatrixXd Mdd(nd, nd);
  b->Mqd.resize(nq, nd);
  for (int c = 0; c < nd; ++c) {
    const double* col = SUNDenseMatrix_Column(A, b->dynamic[c]);
    for (int r = 0; r < nd; ++r) Mdd(r, c) = col[b->dynamic[r]];
    for (int r = 0; r < nq; ++r) b->Mqd(r, c) = col[b->quadrature[r]];
  }
  b->lu.compute(Mdd);
  const Eigen::VectorXd d = b->lu.matrixLU().diagonal().cwiseAbs();
  return d.allFinite() && d.minCoeff() > 0.0 ? 0 : 1;  // > 0: CVODE retries with a new Jacobian
}
int block_solve(SUNLinearSolver S, SUNMatrix, N_Vector x, N_Vector rhs, realtype) {
  auto* b = static_cast<BlockSolver*>(S->content);
  const double* bv = N_VGetArrayPointer(rhs);
  double* xv = N_VGetArrayPointer(x);
  const int nd = static_cast<int>(b->dynamic.size()), nq = static_cast<int>(b->quadrature.size());
  Eigen::VectorXd bd(nd);
  for (int r = 0; r < nd; ++r) bd[r] = bv[b->dynamic[r]];
  const Eigen::VectorXd xd = b->lu.solve(bd);
  const Eigen::VectorXd mx = b->Mqd * xd;
  for (int r = 0; r < nd; ++r) xv[b->dynamic[r]] = xd[r];
  for (int r = 0; r < nq; ++r) xv[b->quadrature[r]] = bv[b->quadrature[r]] - mx[r];
  return 0;
}
int block_free(SUNLinearSolver S) {
  if (!S) return 0;
  delete static_cast<BlockSolver*>(S->content);
  S->content = nullptr;
  SUNLinSolFreeEmpty(S);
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
  check(CVodeSetUserData(m.cvode, &m), "CVodeSetUserData");
  check(CVodeSVtolerances(m.cvode, o.relative_tolerance, m.abstol), "CVodeSVtolerances");
  m.A = SUNDenseMatrix(m.n, m.n, m.ctx);
  m.skip_column.assign(static_cast<std::size_t>(m.n), 0);
  for (int q : system.quadrature_components())
    if (q >= 0 && q < m.n) m.skip_column[q] = 1;
  {
    auto* block = new BlockSolver;
    for (int i = 0; i < m.n; ++i) (m.skip_column[i] ? block->quadrature : block->dynamic).push_back(i);
    m.LS = SUNLinSolNewEmpty(m.ctx);
    m.LS->content = block;
    m.LS->ops->gettype = block_type;
    m.LS->ops->getid = block_id;
    m.LS->ops->initialize = block_initialize;
    m.LS->ops->setup = block_setup;
    m.LS->ops->solve = block_solve;
    m.LS->ops->free = block_free;
  }
  check(CVodeSetLinearSolver(m.cvode, m.LS, m.A), "CVodeSetLinearSolver");
  check(CVodeSetJacFn(m.cvode, jacobian_callback), "CVodeSetJacFn");
  check(CVodeSetMaxNumSteps(m.cvode, o.max_steps_per_call), "CVodeSetMaxNumSteps");
  if (o.max_step > 0) check(CVodeSetMaxStep(m.cvode, o.max_step), "CVodeSetMaxStep");
  if (o.nonlinear_convergence > 0)
    check(CVodeSetNonlinConvCoef(m.cvode, o.nonlinear_convergence), "CVodeSetNonlinConvCoef");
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
  if (t_stop_ > t) check(CVodeSetStopTime(m.cvode, t_stop_), "CVodeSetStopTime");  // ReInit clears it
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
