// Correction tensor of the paper's section 3 (cf. Bonet & Lok 1999,
// Randles & Libersky 1996):
//   B^{ab} = sum_j V_j (x_j - x_i)^a dW_ij/dx_i^b,   C = B^{-1},
//   dv^a/dx^b = sum_j V_j (v_j - v_i)^a sum_g dW_ij/dx_i^g C^{gb} = (G C)^{ab}.
// For a radial kernel B is symmetric positive semi-definite and close to the
// identity in the interior of a regular particle distribution.
//
// Fallback: where B is ill-conditioned (free surfaces with few neighbours,
// isolated particles or pairs) the inverse amplifies noise.  We accept the
// correction only if every eigenvalue of B lies in [1/limit, limit]
// (limit = 5 by default, the bound on |C| that miluphcuda uses), otherwise
// C = identity, i.e. the standard SPH gradient.  The closed-form eigenvalues
// serve only the test; they lose digits when eigenvalues are degenerate
// (a perfect lattice), the cofactor inverse does not.
#pragma once

#include <Eigen/Dense>

namespace ssph {

// Whether every eigenvalue of the symmetric B (its upper-left dim x dim block)
// exceeds a: B - a I positive definite, by its leading principal minors
// (Sylvester's criterion).  No eigen-decomposition: the common case of the
// interior, all eigenvalues near 1, costs a few products.
inline bool eigenvalues_above(const Eigen::Matrix3d &B, double a, int dim)
{
  const Eigen::Matrix3d M = B - a * Eigen::Matrix3d::Identity();
  if (!(M(0, 0) > 0.0) || !(M(0, 0) * M(1, 1) - M(0, 1) * M(1, 0) > 0.0)) return false;
  return dim == 2 || M.determinant() > 0.0;
}
// ... and every one is below b: b I - B positive definite
inline bool eigenvalues_below(const Eigen::Matrix3d &B, double b, int dim)
{
  return eigenvalues_above(-B, -b, dim);
}

struct CorrectionResult {
  Eigen::Matrix3d C;
  bool corrected;    // false: fallback to the identity
};

// B: symmetric 3x3 (in 2D only the upper-left 2x2 block is used).
inline CorrectionResult correction_tensor(const Eigen::Matrix3d &B, int dim, double limit)
{
  CorrectionResult res{Eigen::Matrix3d::Identity(), false};
  if (!(limit > 1.0)) return res;
  if (!eigenvalues_above(B, 1.0 / limit, dim) || !eigenvalues_below(B, limit, dim)) return res;
  if (dim == 2) res.C.topLeftCorner<2, 2>() = B.topLeftCorner<2, 2>().inverse();
  else res.C = B.inverse();    // cofactor inverse: accurate also for degenerate eigenvalues
  res.corrected = true;
  return res;
}

// The force correction that keeps angular momentum exact (pair ssph
// correction angular).  The pair force sum_j m_i m_j (F_i + F_j) grad_i W_ij
// exerts no net torque when F_i M_i is symmetric for every i, with the moment
// matrix M_i = sum_j m_j grad_i W_ij (x) x_ij = -rho_i B_i of the *force*
// configuration (Bonet & Lok 1999, CMAME 180, 97, for the corrected
// gradient in the momentum equation).  With the deviatoric force stress
// P S P K (and -p I, which M keeps symmetric by itself):
//   K = sum_k q_k q_k^T / lambda_k,   P = sum_k q_k q_k^T
// over the eigenpairs (lambda_k, q_k) of B with lambda_k >= 1/limit (all of
// them in the interior: K = B^-1, P = I; fewer at a surface with too few
// neighbours, none for an isolated particle), P S P K M = -rho P S P is
// symmetric for any S: the stress acts only along the directions the
// neighbours span, and it acts there with the exactly inverted moment.
// Eigenvalues above limit are kept (their inverse is small).
struct TorqueFreeCorrection {
  Eigen::Matrix3d K = Eigen::Matrix3d::Zero();
  Eigen::Matrix3d P = Eigen::Matrix3d::Zero();
  int rank = 0;    // directions kept; dim: the full inverse
};

inline TorqueFreeCorrection torque_free_correction(const Eigen::Matrix3d &B, int dim, double limit)
{
  TorqueFreeCorrection r;
  const double floor = 1.0 / limit;
  if (eigenvalues_above(B, floor, dim)) {    // the interior: the full inverse, no eigenvectors needed
    if (dim == 2) {
      r.K.topLeftCorner<2, 2>() = B.topLeftCorner<2, 2>().inverse();
      r.P.topLeftCorner<2, 2>().setIdentity();
    } else {
      r.K = B.inverse();    // cofactor inverse: exact to round-off, also for degenerate eigenvalues
      r.P.setIdentity();
    }
    r.rank = dim;
    return r;
  }
  if (dim == 2) {
    const Eigen::Matrix2d b = B.topLeftCorner<2, 2>();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(b);
    const Eigen::Vector2d lam = es.eigenvalues();
    for (int k = 0; k < 2; k++)
      if (lam(k) >= floor) {
        const Eigen::Vector2d q = es.eigenvectors().col(k);
        r.K.topLeftCorner<2, 2>() += q * q.transpose() / lam(k);
        r.P.topLeftCorner<2, 2>() += q * q.transpose();
        r.rank++;
      }
    return r;
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(B);
  const Eigen::Vector3d lam = es.eigenvalues();    // ascending
  for (int k = 0; k < 3; k++)
    if (lam(k) >= floor) {
      const Eigen::Vector3d q = es.eigenvectors().col(k);
      r.K += q * q.transpose() / lam(k);
      r.P += q * q.transpose();
      r.rank++;
    }
  return r;
}

}    // namespace ssph
