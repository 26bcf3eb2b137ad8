#pragma once
// A thin RAII owner of a CHOLMOD Cholesky factorisation of a sparse symmetric positive
// definite matrix, with the symbolic analysis kept across numeric refactorisations and
// low-rank update/downdate (LDL' +- C C') for changing sets of springs.
//
// Each object owns its own cholmod_common: two factorisations can live in one process.
#include <Eigen/Dense>
#include <Eigen/Sparse>
#include <memory>
#include <vector>

namespace ringtwist::fea {

class CholmodFactor {
 public:
  enum class Kind {
    Auto,        ///< CHOLMOD chooses from the analysis (flops per nonzero of L)
    Simplicial,  ///< LDL'; rank updates are cheap (no conversion)
    Supernodal,  ///< LL' with BLAS-3 supernodes; fastest for large, wide-front frames
  };

  /// Outcome of a numeric factorisation.
  struct Status {
    bool positive_definite = true;
    int failed_column = -1;  ///< ORIGINAL row/column index where positivity failed
  };

  explicit CholmodFactor(Kind kind = Kind::Auto);
  ~CholmodFactor();
  CholmodFactor(const CholmodFactor&) = delete;
  CholmodFactor& operator=(const CholmodFactor&) = delete;
  CholmodFactor(CholmodFactor&&) noexcept;
  CholmodFactor& operator=(CholmodFactor&&) noexcept;

  /// Symbolic analysis (fill-reducing ordering) of the pattern of `upper`, a square matrix
  /// of which only the upper triangle is read. Must be compressed.
  void analyze(const Eigen::SparseMatrix<double, Eigen::ColMajor, int>& upper);
  /// Numeric factorisation of a matrix with the analysed pattern (upper triangle read).
  Status factorize(const Eigen::SparseMatrix<double, Eigen::ColMajor, int>& upper);
  /// Solves A x = b with the current factor.
  [[nodiscard]] Eigen::VectorXd solve(const Eigen::VectorXd& b) const;
  /// A <- A + C C' (update) or A - C C' (downdate); C is n x r in ORIGINAL row order.
  /// Returns false if a downdate lost positive definiteness.
  bool update(const Eigen::SparseMatrix<double, Eigen::ColMajor, int>& C, bool add);

  [[nodiscard]] int size() const { return n_; }
  /// True if the analysed factor is supernodal (rank updates would convert it).
  [[nodiscard]] bool is_supernodal() const;

 private:
  [[nodiscard]] bool has_factor() const;
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int n_ = -1;
};

}  // namespace ringtwist::fea
