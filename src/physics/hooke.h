// Hooke's law with the objective Jaumann rate:
//   dS/dt = 2 mu (eps_dot - 1/3 tr(eps_dot) I) + R S - S R,
//   eps_dot = (L + L^T)/2,  R = (L - L^T)/2,  L^{ab} = dv^a/dx^b.
// Sign: for a rigid rotation v = W x, L = R = W and S(t) = Q S0 Q^T with
// dQ/dt = W Q, so dS/dt = W S - S W.  The paper's eq. (6) index order reads
// S R - R S, which would rotate the stress against the body (see
// REFERENCE.md).  In 2D (LAMMPS dimension 2) this is plane strain: the
// trace is taken over all three (zero-rate) axes, so S_zz != 0 in general.
#pragma once

#include <Eigen/Dense>

namespace ssph {

inline Eigen::Matrix3d jaumann_stress_rate(const Eigen::Matrix3d &L, const Eigen::Matrix3d &S, double mu)
{
  const Eigen::Matrix3d eps = 0.5 * (L + L.transpose());
  const Eigen::Matrix3d R = 0.5 * (L - L.transpose());
  const double tr = eps.trace();
  return 2.0 * mu * (eps - (tr / 3.0) * Eigen::Matrix3d::Identity()) + R * S - S * R;
}

}    // namespace ssph
