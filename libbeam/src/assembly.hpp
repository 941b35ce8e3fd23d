#pragma once
// Assembly of the sectional operators (internal to libbeam).
//
// Warping w = (w1, w2, w3) is interpolated by the element shape functions, 3 unknowns per node in
// the order 3*node + {0, 1, 2}. With eps = B w + S dw/dx1 + Z psi (Voigt order 11, 22, 33, 23, 13,
// 12; psi the six beam strains) the energy per unit length involves
//   E = int B^T D B,  C = int B^T D S,  M = int S^T D S
// and, because Z psi is exactly S N applied to the nodal values G psi of a linear field,
//   R = int B^T D Z = C G,  L = int S^T D Z = M G,  A = int Z^T D Z = G^T M G.
// So only E, C and M are assembled; they share one sparsity pattern (node adjacency x 3 x 3).
#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "cbm/beam/section_mesh.hpp"

namespace cbm::beam::detail {

using SpMat = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;
using Dense6 = Eigen::Matrix<double, Eigen::Dynamic, 6>;

struct NodeGraph {
  std::vector<int> start;  // start[i]..start[i+1]: sorted neighbour nodes of node i (itself included)
  std::vector<int> nbr;
};

/// Lower triangle of a symmetric matrix in compressed columns; the diagonal entry leads each column.
struct LowerCsc {
  std::vector<int> colptr, rowind;
  std::vector<double> values;
};

/// What the analysis needs from the element loop. C and M are never stored: R = C G and L = M G are
/// accumulated directly, and products with C, C^T and M are formed matrix-free, element by element, when needed.
struct Operators {
  NodeGraph graph;
  LowerCsc E;
  Dense6 R, L;
  Eigen::Matrix<double, 6, 6> A;
  std::vector<char> node_used;
};

struct MassMoments {
  double area = 0, ax2 = 0, ax3 = 0;                             // int 1, x2, x3 dA
  double m = 0, mx2 = 0, mx3 = 0, mx22 = 0, mx33 = 0, mx23 = 0;  // int rho (1, x2, x3, x2^2, x3^2, x2 x3) dA
};

Operators assemble_operators(const SectionMesh& mesh);
MassMoments mass_moments(const SectionMesh& mesh);

/// CX = C X, CtX = C^T X and MX = M X for a block X (3 n_nodes x k, k <= 8), matrix-free at the
/// quadrature points of each element.
void coupling_products(const SectionMesh& mesh, const Eigen::MatrixXd& X, Eigen::MatrixXd& CX, Eigen::MatrixXd& CtX,
                       Eigen::MatrixXd& MX);

/// Replaces the pinned DOFs' rows and columns by unit ones scaled by `diag` (in place).
void pin(LowerCsc& E, const std::vector<char>& pinned, double diag);
/// Mean of the diagonal of E.
double mean_diagonal(const LowerCsc& E);

}  // namespace cbm::beam::detail
