#include "fea/cholmod_factor.hpp"

#include <cholmod.h>

#include <string>

#include "fea/error.hpp"

namespace ringtwist::fea {

using Sparse = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

struct CholmodFactor::Impl {
  cholmod_common common{};
  cholmod_factor* L = nullptr;
  Impl() {
    cholmod_start(&common);
    common.print = 0;  // errors are reported by exceptions, not printed
  }
  ~Impl() {
    if (L) cholmod_free_factor(&L, &common);
    cholmod_finish(&common);
  }
  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;
};

namespace {
cholmod_sparse view(const Sparse& A, int stype) {
  if (!A.isCompressed()) throw SolverError("internal: CHOLMOD needs a compressed matrix");
  cholmod_sparse s{};
  s.nrow = static_cast<size_t>(A.rows());
  s.ncol = static_cast<size_t>(A.cols());
  s.nzmax = static_cast<size_t>(A.nonZeros());
  s.p = const_cast<int*>(A.outerIndexPtr());
  s.i = const_cast<int*>(A.innerIndexPtr());
  s.nz = nullptr;
  s.x = const_cast<double*>(A.valuePtr());
  s.z = nullptr;
  s.stype = stype;
  s.itype = CHOLMOD_INT;
  s.xtype = CHOLMOD_REAL;
  s.dtype = CHOLMOD_DOUBLE;
  s.sorted = 1;
  s.packed = 1;
  return s;
}
}  // namespace

CholmodFactor::CholmodFactor(Kind kind) : impl_(std::make_unique<Impl>()) {
  impl_->common.supernodal = kind == Kind::Simplicial   ? CHOLMOD_SIMPLICIAL
                             : kind == Kind::Supernodal ? CHOLMOD_SUPERNODAL
                                                        : CHOLMOD_AUTO;
  impl_->common.final_ll = false;
}
CholmodFactor::~CholmodFactor() = default;
CholmodFactor::CholmodFactor(CholmodFactor&&) noexcept = default;
CholmodFactor& CholmodFactor::operator=(CholmodFactor&&) noexcept = default;

bool CholmodFactor::has_factor() const {
  return impl_ && impl_->L != nullptr;
}

bool CholmodFactor::is_supernodal() const {
  return has_factor() && impl_->L->is_super;
}

void CholmodFactor::analyze(const Sparse& upper) {
  if (upper.rows() != upper.cols())
    throw SolverError("internal: matrix to factorise is not square");
  if (impl_->L) cholmod_free_factor(&impl_->L, &impl_->common);
  cholmod_sparse A = view(upper, 1);
  impl_->L = cholmod_analyze(&A, &impl_->common);
  if (!impl_->L || impl_->common.status < CHOLMOD_OK)
    throw SolverError("CHOLMOD symbolic analysis failed (status " +
                      std::to_string(impl_->common.status) + ")");
  n_ = static_cast<int>(upper.rows());
}

CholmodFactor::Status CholmodFactor::factorize(const Sparse& upper) {
  if (!has_factor() || upper.rows() != n_) throw SolverError("internal: factorize before analyze");
  cholmod_sparse A = view(upper, 1);
  const int ok = cholmod_factorize(&A, impl_->L, &impl_->common);
  Status st;
  if (impl_->common.status == CHOLMOD_NOT_POSDEF) {
    st.positive_definite = false;
    const int minor = static_cast<int>(impl_->L->minor);
    const int* perm = static_cast<const int*>(impl_->L->Perm);
    st.failed_column = (perm && minor < n_) ? perm[minor] : minor;
    return st;
  }
  if (!ok || impl_->common.status < CHOLMOD_OK)
    throw SolverError("CHOLMOD numeric factorisation failed (status " +
                      std::to_string(impl_->common.status) + ")");
  return st;
}

Eigen::VectorXd CholmodFactor::solve(const Eigen::VectorXd& b) const {
  if (!has_factor() || b.size() != n_) throw SolverError("internal: solve without a factor");
  cholmod_dense B{};
  B.nrow = static_cast<size_t>(n_);
  B.ncol = 1;
  B.nzmax = static_cast<size_t>(n_);
  B.d = static_cast<size_t>(n_);
  B.x = const_cast<double*>(b.data());
  B.z = nullptr;
  B.xtype = CHOLMOD_REAL;
  B.dtype = CHOLMOD_DOUBLE;
  cholmod_dense* X = cholmod_solve(CHOLMOD_A, impl_->L, &B, &impl_->common);
  if (!X)
    throw SolverError("CHOLMOD solve failed (status " + std::to_string(impl_->common.status) + ")");
  Eigen::VectorXd x = Eigen::Map<const Eigen::VectorXd>(static_cast<const double*>(X->x), n_);
  cholmod_free_dense(&X, &impl_->common);
  return x;
}

bool CholmodFactor::update(const Sparse& C, bool add) {
  if (!has_factor() || C.rows() != n_) throw SolverError("internal: update without a factor");
  if (C.cols() == 0) return true;
  // CHOLMOD wants the rows of C in the factor's (permuted) order.
  const int* perm = static_cast<const int*>(impl_->L->Perm);
  std::vector<int> inverse(n_);
  for (int k = 0; k < n_; ++k) inverse[perm ? perm[k] : k] = k;
  std::vector<Eigen::Triplet<double, int>> trip;
  trip.reserve(static_cast<size_t>(C.nonZeros()));
  for (int j = 0; j < C.outerSize(); ++j)
    for (Sparse::InnerIterator it(C, j); it; ++it)
      trip.emplace_back(inverse[it.row()], j, it.value());
  Sparse Cp(n_, C.cols());
  Cp.setFromTriplets(trip.begin(), trip.end());
  Cp.makeCompressed();
  cholmod_sparse cs = view(Cp, 0);
  const int ok = cholmod_updown(add ? 1 : 0, &cs, impl_->L, &impl_->common);
  if (impl_->common.status == CHOLMOD_NOT_POSDEF) return false;
  if (!ok || impl_->common.status < CHOLMOD_OK)
    throw SolverError("CHOLMOD update/downdate failed (status " +
                      std::to_string(impl_->common.status) + ")");
  return true;
}

}  // namespace ringtwist::fea
