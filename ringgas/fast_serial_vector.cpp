#include "ringgas/fast_serial_vector.hpp"

#include <cmath>
#include <stdexcept>

namespace ringtwist::ringgas {

namespace {

using Real = realtype;
using Index = sunindextype;

inline Index len(N_Vector v) {
  return NV_LENGTH_S(v);
}
inline Real* dat(N_Vector v) {
  return NV_DATA_S(v);
}

void linear_sum(Real a, N_Vector x, Real b, N_Vector y, N_Vector z) {
  const Index n = len(x);
  const Real* xd = dat(x);
  const Real* yd = dat(y);
  Real* zd = dat(z);
  // The cases SUNDIALS distinguishes, with its operations, so that the bits agree.
  if (a == 1.0 && b == 1.0) {
    for (Index i = 0; i < n; ++i) zd[i] = xd[i] + yd[i];
  } else if (a == 1.0 && b == -1.0) {
    for (Index i = 0; i < n; ++i) zd[i] = xd[i] - yd[i];
  } else if (a == -1.0 && b == 1.0) {
    for (Index i = 0; i < n; ++i) zd[i] = yd[i] - xd[i];
  } else if (a == 1.0) {
    for (Index i = 0; i < n; ++i) zd[i] = b * yd[i] + xd[i];
  } else if (b == 1.0) {
    for (Index i = 0; i < n; ++i) zd[i] = a * xd[i] + yd[i];
  } else if (a == -1.0) {
    for (Index i = 0; i < n; ++i) zd[i] = b * yd[i] - xd[i];
  } else if (b == -1.0) {
    for (Index i = 0; i < n; ++i) zd[i] = a * xd[i] - yd[i];
  } else if (a == b) {
    for (Index i = 0; i < n; ++i) zd[i] = a * (xd[i] + yd[i]);
  } else if (a == -b) {
    for (Index i = 0; i < n; ++i) zd[i] = a * (xd[i] - yd[i]);
  } else {
    for (Index i = 0; i < n; ++i) zd[i] = a * xd[i] + b * yd[i];
  }
}

void constant(Real c, N_Vector z) {
  const Index n = len(z);
  Real* zd = dat(z);
  for (Index i = 0; i < n; ++i) zd[i] = c;
}

void prod(N_Vector x, N_Vector y, N_Vector z) {
  const Index n = len(x);
  const Real* xd = dat(x);
  const Real* yd = dat(y);
  Real* zd = dat(z);
  for (Index i = 0; i < n; ++i) zd[i] = xd[i] * yd[i];
}

void div(N_Vector x, N_Vector y, N_Vector z) {
  const Index n = len(x);
  const Real* xd = dat(x);
  const Real* yd = dat(y);
  Real* zd = dat(z);
  for (Index i = 0; i < n; ++i) zd[i] = xd[i] / yd[i];
}

void scale(Real c, N_Vector x, N_Vector z) {
  const Index n = len(x);
  const Real* xd = dat(x);
  Real* zd = dat(z);
  if (c == 1.0) {
    for (Index i = 0; i < n; ++i) zd[i] = xd[i];
  } else if (c == -1.0) {
    for (Index i = 0; i < n; ++i) zd[i] = -xd[i];
  } else {
    for (Index i = 0; i < n; ++i) zd[i] = c * xd[i];
  }
}

void absolute(N_Vector x, N_Vector z) {
  const Index n = len(x);
  const Real* xd = dat(x);
  Real* zd = dat(z);
  for (Index i = 0; i < n; ++i) zd[i] = std::fabs(xd[i]);
}

void inverse(N_Vector x, N_Vector z) {
  const Index n = len(x);
  const Real* xd = dat(x);
  Real* zd = dat(z);
  for (Index i = 0; i < n; ++i) zd[i] = 1.0 / xd[i];
}

void add_const(N_Vector x, Real b, N_Vector z) {
  const Index n = len(x);
  const Real* xd = dat(x);
  Real* zd = dat(z);
  for (Index i = 0; i < n; ++i) zd[i] = xd[i] + b;
}

Real dot(N_Vector x, N_Vector y) {
  const Index n = len(x);
  const Real* xd = dat(x);
  const Real* yd = dat(y);
  Real s = 0.0;
  for (Index i = 0; i < n; ++i) s += xd[i] * yd[i];
  return s;
}

Real max_norm(N_Vector x) {
  const Index n = len(x);
  const Real* xd = dat(x);
  Real m = 0.0;
  for (Index i = 0; i < n; ++i)
    if (std::fabs(xd[i]) > m) m = std::fabs(xd[i]);
  return m;
}

Real wsqr_sum(N_Vector x, N_Vector w) {
  const Index n = len(x);
  const Real* xd = dat(x);
  const Real* wd = dat(w);
  Real s = 0.0;
  for (Index i = 0; i < n; ++i) {
    const Real p = xd[i] * wd[i];
    s += p * p;
  }
  return s;
}

Real wsqr_sum_mask(N_Vector x, N_Vector w, N_Vector id) {
  const Index n = len(x);
  const Real* xd = dat(x);
  const Real* wd = dat(w);
  const Real* idd = dat(id);
  Real s = 0.0;
  for (Index i = 0; i < n; ++i) {
    if (idd[i] > 0.0) {
      const Real p = xd[i] * wd[i];
      s += p * p;
    }
  }
  return s;
}

Real wrms_norm(N_Vector x, N_Vector w) {
  return std::sqrt(wsqr_sum(x, w) / static_cast<Real>(len(x)));
}

Real wrms_norm_mask(N_Vector x, N_Vector w, N_Vector id) {
  return std::sqrt(wsqr_sum_mask(x, w, id) / static_cast<Real>(len(x)));
}

Real minimum(N_Vector x) {
  const Index n = len(x);
  const Real* xd = dat(x);
  Real m = xd[0];
  for (Index i = 1; i < n; ++i)
    if (xd[i] < m) m = xd[i];
  return m;
}

Real wl2_norm(N_Vector x, N_Vector w) {
  return std::sqrt(wsqr_sum(x, w));
}

Real l1_norm(N_Vector x) {
  const Index n = len(x);
  const Real* xd = dat(x);
  Real s = 0.0;
  for (Index i = 0; i < n; ++i) s += std::fabs(xd[i]);
  return s;
}

void compare(Real c, N_Vector x, N_Vector z) {
  const Index n = len(x);
  const Real* xd = dat(x);
  Real* zd = dat(z);
  for (Index i = 0; i < n; ++i) zd[i] = std::fabs(xd[i]) >= c ? 1.0 : 0.0;
}

booleantype inv_test(N_Vector x, N_Vector z) {
  const Index n = len(x);
  const Real* xd = dat(x);
  Real* zd = dat(z);
  booleantype ok = SUNTRUE;
  for (Index i = 0; i < n; ++i) {
    if (xd[i] == 0.0) {
      ok = SUNFALSE;
    } else {
      zd[i] = 1.0 / xd[i];
    }
  }
  return ok;
}

// Constraint codes (CVODE's): 2 means > 0, 1 means >= 0, -1 means <= 0, -2 means < 0.
booleantype constr_mask(N_Vector c, N_Vector x, N_Vector m) {
  const Index n = len(x);
  const Real* cd = dat(c);
  const Real* xd = dat(x);
  Real* md = dat(m);
  bool all = true;
  for (Index i = 0; i < n; ++i) {
    md[i] = 0.0;
    if (cd[i] == 0.0) continue;
    const bool strict = std::fabs(cd[i]) > 1.5;
    const Real v = xd[i] * cd[i];
    const bool bad = strict ? v <= 0.0 : v < 0.0;
    if (bad) {
      all = false;
      md[i] = 1.0;
    }
  }
  return all ? SUNTRUE : SUNFALSE;
}

Real min_quotient(N_Vector num, N_Vector denom) {
  const Index n = len(num);
  const Real* nd = dat(num);
  const Real* dd = dat(denom);
  bool found = false;
  Real m = BIG_REAL;
  for (Index i = 0; i < n; ++i) {
    if (dd[i] == 0.0) continue;
    const Real q = nd[i] / dd[i];
    if (!found || q < m) m = q;
    found = true;
  }
  return m;
}

}  // namespace

void install_fast_serial_ops(N_Vector v) {
  if (v == nullptr || N_VGetVectorID(v) != SUNDIALS_NVEC_SERIAL)
    throw std::invalid_argument("install_fast_serial_ops: not a serial N_Vector");
  N_Vector_Ops o = v->ops;
  o->nvlinearsum = linear_sum;
  o->nvconst = constant;
  o->nvprod = prod;
  o->nvdiv = div;
  o->nvscale = scale;
  o->nvabs = absolute;
  o->nvinv = inverse;
  o->nvaddconst = add_const;
  o->nvdotprod = dot;
  o->nvmaxnorm = max_norm;
  o->nvwrmsnorm = wrms_norm;
  o->nvwrmsnormmask = wrms_norm_mask;
  o->nvmin = minimum;
  o->nvwl2norm = wl2_norm;
  o->nvl1norm = l1_norm;
  o->nvcompare = compare;
  o->nvinvtest = inv_test;
  o->nvconstrmask = constr_mask;
  o->nvminquotient = min_quotient;
  o->nvdotprodlocal = dot;
  o->nvmaxnormlocal = max_norm;
  o->nvminlocal = minimum;
  o->nvl1normlocal = l1_norm;
  o->nvinvtestlocal = inv_test;
  o->nvconstrmasklocal = constr_mask;
  o->nvminquotientlocal = min_quotient;
  o->nvwsqrsumlocal = wsqr_sum;
  o->nvwsqrsummasklocal = wsqr_sum_mask;
}

}  // namespace ringtwist::ringgas
