// SPDX-License-Identifier: GPL-2.0-only
// Small helpers for the physics tests: particle sets and the SPH sums of
// the velocity gradient (the same sums pair ssph accumulates per pair), and
// one particle of a uniform neighbourhood stepped through the state update.
#pragma once

#include "physics/kernel.h"
#include "physics/state_update.h"
#include "physics/voigt.h"

#include <Eigen/Dense>
#include <random>
#include <vector>

namespace ssph_test {

struct Particles {
  std::vector<Eigen::Vector3d> x;
  double volume = 0.0;    // m/rho, equal for all
};

// Simple cubic lattice of spacing dx inside a ball (3D) or disc (2D) of
// radius R, each particle displaced by up to `jitter`*dx in each direction.
inline Particles lattice_ball(int dim, double dx, double R, double jitter, unsigned seed)
{
  Particles p;
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-jitter * dx, jitter * dx);
  const int n = static_cast<int>(R / dx) + 1;
  for (int i = -n; i <= n; i++)
    for (int j = -n; j <= n; j++)
      for (int k = (dim == 3 ? -n : 0); k <= (dim == 3 ? n : 0); k++) {
        Eigen::Vector3d x(i * dx, j * dx, k * dx);
        if (x.norm() > R) continue;
        x(0) += u(gen);
        x(1) += u(gen);
        if (dim == 3) x(2) += u(gen);
        p.x.push_back(x);
      }
  p.volume = dim == 3 ? dx * dx * dx : dx * dx;
  return p;
}

// G = sum_j V (v_j - v_i) (x) grad_i W_ij,  B = sum_j V (x_j - x_i) (x) grad_i W_ij
inline void gradient_sums(const Particles &p, const std::vector<Eigen::Vector3d> &v,
                          const ssph::CubicSpline &W, std::size_t i, Eigen::Matrix3d &G,
                          Eigen::Matrix3d &B)
{
  G.setZero();
  B.setZero();
  for (std::size_t j = 0; j < p.x.size(); j++) {
    if (j == i) continue;
    const Eigen::Vector3d d = p.x[i] - p.x[j];
    const double r = d.norm();
    if (r >= W.support()) continue;
    const Eigen::Vector3d g = W.dw_over_r(r) * d;
    G += p.volume * (v[j] - v[i]) * g.transpose();
    B += p.volume * (p.x[j] - p.x[i]) * g.transpose();
  }
}

// the sums of a gradient pass of an atom of density rho whose neighbourhood
// sees the velocity gradient L and the moment matrix B (the pass sums rho G and rho B)
struct Sums {
  double v[16] = {}, m[12] = {};
  Sums(double rho, const Eigen::Matrix3d &L, const Eigen::Matrix3d &B = Eigen::Matrix3d::Identity())
  {
    for (int a = 0; a < 3; a++)
      for (int b = 0; b < 3; b++) v[ssph::Plan::G + 3 * a + b] = rho * L(a, b);
    ssph::sym_to6(rho * B, v + ssph::Plan::B);
    ssph::sym_to6(rho * B, m + ssph::Plan::BF);
    ssph::sym_to6(rho * B, m + ssph::Plan::BA);
  }
};

// A particle of a uniform neighbourhood (B = I) with its state, of a material
// whose EOS may have the internal energy e and history (kept in hist)
struct StateParticle {
  double rho, p = 0.0, e = 0.0;
  double mass = 1.0;
  double hist[8] = {};
  double S[6] = {0, 0, 0, 0, 0, 0};
};

// one step of the particle under L over dt, with the heat q handed over; its state moves
inline ssph::AtomUpdate step_particle(const ssph::Material &mat, StateParticle &a, const Eigen::Matrix3d &L,
                                      double dt, double q = 0.0, ssph::Correction corr = ssph::Correction::OFF)
{
  ssph::Scheme sc;
  sc.correction = corr;
  const ssph::Plan plan = ssph::make_plan(sc, mat.has_strength());
  const Sums s(a.rho, L);
  ssph::AtomStep in{&mat, a.mass, s.v, s.m, a.rho, a.p, a.S, a.hist, nullptr, 0, 1, 1.0, 1.0};
  in.energy = a.e;
  in.heat = q;
  ssph::AtomUpdate u{};
  ssph::update_atom(sc, plan, 3, dt, in, u);
  if (u.invalid) return u;
  a.rho = u.rho;
  a.p = u.p;
  a.e = u.energy;
  for (int k = 0; k < 6; k++) a.S[k] = u.S[k];
  return u;
}

}    // namespace ssph_test
