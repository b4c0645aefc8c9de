// CHOLMOD (SuiteSparse) as linear_response uses it, shared with bench/bench_moduli.cpp's
// comparisons of orderings: the workspace with a factor, freed on every path out, and a view of
// an Eigen matrix's compressed lower triangle.
#pragma once

#include <cholmod.h>

#include <Eigen/SparseCore>

namespace anisogran {

// CHOLMOD's workspace (supernodal, silent: failures become exceptions with their own message),
// and a factor in it.
class Cholmod {
 public:
  Cholmod() {
    cholmod_start(&common_);
    common_.print = 0;
    common_.supernodal = CHOLMOD_SUPERNODAL;
  }
  ~Cholmod() {
    if (factor_ != nullptr) cholmod_free_factor(&factor_, &common_);
    cholmod_finish(&common_);
  }
  Cholmod(const Cholmod&) = delete;
  Cholmod& operator=(const Cholmod&) = delete;

  cholmod_common& common() { return common_; }
  cholmod_factor*& factor() { return factor_; }

 private:
  cholmod_common common_{};
  cholmod_factor* factor_ = nullptr;
};

// A CHOLMOD view (no copy) of `lower`, a compressed matrix holding the lower triangle of a
// symmetric one; xtype CHOLMOD_REAL for its values, CHOLMOD_PATTERN for its pattern alone.
inline cholmod_sparse cholmod_lower_view(Eigen::SparseMatrix<double>& lower, int xtype) {
  cholmod_sparse m{};
  m.nrow = m.ncol = static_cast<std::size_t>(lower.rows());
  m.nzmax = static_cast<std::size_t>(lower.nonZeros());
  m.p = lower.outerIndexPtr();
  m.i = lower.innerIndexPtr();
  m.x = lower.valuePtr();
  m.stype = -1;  // symmetric, lower triangle stored
  m.itype = CHOLMOD_INT;
  m.xtype = xtype;
  m.dtype = CHOLMOD_DOUBLE;
  m.sorted = 1;
  m.packed = 1;
  return m;
}

}  // namespace anisogran
