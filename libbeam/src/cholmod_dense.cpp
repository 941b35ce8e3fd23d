#include "cholmod_dense.hpp"

#include <cstring>

#include "cbm/error.hpp"

namespace cbm::beam::detail {

Eigen::MatrixXd cholmod_solve_dense(cholmod_factor* L, cholmod_common* c, const Eigen::MatrixXd& B) {
  cholmod_dense b{};
  b.nrow = B.rows();
  b.ncol = B.cols();
  b.nzmax = B.size();
  b.d = B.rows();
  b.x = const_cast<double*>(B.data());
  b.xtype = CHOLMOD_REAL;
  b.dtype = CHOLMOD_DOUBLE;
  cholmod_dense* x = cholmod_solve(CHOLMOD_A, L, &b, c);
  if (!x) throw NumericalError("CHOLMOD solve failed");
  Eigen::MatrixXd X(B.rows(), B.cols());
  std::memcpy(X.data(), x->x, sizeof(double) * B.size());
  cholmod_free_dense(&x, c);
  return X;
}

void relax_supernodes(cholmod_common* c) {
  // Columns below which a supernode is always merged, or merged while its explicit zeros stay
  // below zrelax[0] (80 %), zrelax[1] (10 %), zrelax[2] (5 %): twice to eight times the defaults.
  c->nrelax[0] = 32;
  c->nrelax[1] = 64;
  c->nrelax[2] = 128;
}

long cholmod_factor_entries(const cholmod_factor* L) { return static_cast<long>(L->is_super ? L->xsize : L->nzmax); }

}  // namespace cbm::beam::detail
