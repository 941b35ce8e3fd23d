#pragma once
// What the two CHOLMOD wrappers (cholesky.cpp: analyse and factorise once; refactor_cholesky.cpp: keep
// the symbolic analysis, redo the numbers) share: the supernode setting of the analysis, and the
// dense solve and factor size once a factor exists. Private: includes cholmod.h.
#include <cholmod.h>

#include <Eigen/Core>

namespace cbm::beam::detail {

/// X = A^-1 B through the factor L (B viewed in place, not copied); NumericalError when CHOLMOD fails.
Eigen::MatrixXd cholmod_solve_dense(cholmod_factor* L, cholmod_common* c, const Eigen::MatrixXd& B);

/// Supernode amalgamation for the warping operators (both wrappers, before cholmod_analyze_p). The
/// relaxed limits nrelax = 32, 64, 128 (CHOLMOD's defaults 4, 16, 48) merge the many small supernodes
/// of these 2-D meshes into larger dense blocks: the factor stores 10-60 % more entries (explicit
/// zeros) and the solves stay as fast, but BLAS-3 gets blocks it runs efficiently on. Measured warm
/// numeric factorisation, one core: UH-60A stations (18,300 DOFs) 0.033 -> 0.021 s (bench_mc);
/// tube tri3 40,800 DOFs 0.089 -> 0.050 s, quad9 316,800 DOFs 0.89 -> 0.67 s (bench_section_solver).
void relax_supernodes(cholmod_common* c);

/// Entries stored in the factor (supernodal: its value array).
long cholmod_factor_entries(const cholmod_factor* L);

}  // namespace cbm::beam::detail
