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

struct CorrectionResult {
  Eigen::Matrix3d C;
  bool corrected;    // false: fallback to the identity
};

// B: symmetric 3x3 (in 2D only the upper-left 2x2 block is used).
inline CorrectionResult correction_tensor(const Eigen::Matrix3d &B, int dim, double limit)
{
  CorrectionResult res{Eigen::Matrix3d::Identity(), false};
  if (!(limit > 1.0)) return res;
  if (dim == 2) {
    Eigen::Matrix2d b = B.topLeftCorner<2, 2>();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es;
    es.computeDirect(b, Eigen::EigenvaluesOnly);
    const Eigen::Vector2d lam = es.eigenvalues();    // ascending
    if (!(lam(0) >= 1.0 / limit && lam(1) <= limit)) return res;
    res.C.topLeftCorner<2, 2>() = b.inverse();
  } else {
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es;
    es.computeDirect(B, Eigen::EigenvaluesOnly);
    const Eigen::Vector3d lam = es.eigenvalues();
    if (!(lam(0) >= 1.0 / limit && lam(2) <= limit)) return res;
    res.C = B.inverse();    // cofactor inverse: accurate also for degenerate eigenvalues
  }
  res.corrected = true;
  return res;
}

}    // namespace ssph
