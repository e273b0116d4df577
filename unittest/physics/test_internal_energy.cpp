// SPDX-License-Identifier: GPL-2.0-only
// The specific internal energy e of a material whose EOS has it (eos
// tillotson, physics/laws/tillotson.h) through the state update of one
// particle (physics/state_update.h): the law as a material's EOS, the step of
// e (the trapezoid of the pressure work, the stress work, the heat, implicit
// in p(rho', e')), and e along a compression against an independent
// integral of the isentrope.
#include "physics/laws/tillotson.h"
#include "physics/state_update.h"
#include "physics/voigt.h"

#include "material_errors.h"
#include "particles.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

using namespace ssph;

namespace {

// the basalt of potentials/rock.ssph (Benz & Asphaug 1999): its law's parameters
const TillotsonParams basalt{2700.0, 2.67e10, 2.67e10, 4.87e8, 4.72e6, 1.82e7, 0.5, 1.5, 5.0, 5.0};

Material rock(const std::string &name = "basalt_tillotson", const std::string &change = "")
{
  return ssph_test::material_of(ssph_test::material_block("rock.ssph", name, change));
}

using Atom = ssph_test::StateParticle;

// one step of the atom (mass 2 kg, set by the tests) under L over dt with the heat q handed over
AtomUpdate step(const Material &mat, Atom &a, const Eigen::Matrix3d &L, double dt, double q = 0.0)
{
  return ssph_test::step_particle(mat, a, L, dt, q);
}

}    // namespace

// The law as a material's EOS: its pressure is physics/tillotson.h's at
// (rho, e); dp/de that of the law; the sound speed not below sqrt(A/rho0)
// (in the cold expanded state the law's c^2 = (A + 2 B mu)/rho0 is below it);
// K(rho) = rho dp/drho of the cold matter (central differences, 1e-6); the
// cold energy the integral of p(rho, 0)/rho^2 (Simpson, 1e-9); an ERROR for
// E_cv <= E_iv.
TEST(InternalEnergy, TillotsonIsTheMaterialsEos)
{
  const Material mat = rock();
  ASSERT_TRUE(mat.eos->internal_energy());
  EXPECT_EQ(mat.eos_law->name, "tillotson");
  for (double eta : {1.2, 0.9}) {
    const double rho = eta * basalt.rho0, e = 2.0e6;
    double p, c, dp_de;
    mat.eos->evaluate_energy(rho, e, nullptr, p, c, dp_de);
    const auto s = tillotson(basalt, rho, e);
    EXPECT_DOUBLE_EQ(p, s.p);
    EXPECT_DOUBLE_EQ(dp_de, s.dp_de);
    EXPECT_NEAR(c * c, std::max(s.sound_speed_squared(rho), basalt.A / basalt.rho0), 1e-9 * c * c);
  }
  double p, c, dp_de;
  mat.eos->evaluate_energy(0.9 * basalt.rho0, 0.0, nullptr, p, c, dp_de);
  EXPECT_DOUBLE_EQ(c, std::sqrt(basalt.A / basalt.rho0));
  const double rho = 1.1 * basalt.rho0, d = 1e-6 * rho;
  const double K = rho * (tillotson(basalt, rho + d, 0.0).p - tillotson(basalt, rho - d, 0.0).p) / (2.0 * d);
  EXPECT_NEAR(mat.eos->bulk_modulus(rho), K, 1e-6 * K);
  for (double eta : {0.8, 1.3}) {
    const int n = 2000;
    const double a = basalt.rho0, b = eta * basalt.rho0, hs = (b - a) / n;
    double u = 0.0;
    for (int k = 0; k <= n; k++) {
      const double r = a + k * hs, w = (k == 0 || k == n) ? 1.0 : (k % 2 ? 4.0 : 2.0);
      u += w * tillotson(basalt, r, 0.0).p / (r * r);
    }
    u *= hs / 3.0;
    EXPECT_NEAR(mat.eos->specific_energy(b, nullptr), u, 1e-9 * std::fabs(u));
  }
  EXPECT_NE(ssph_test::material_error(ssph_test::material_block("rock.ssph", "basalt_tillotson", "tillotson_Ecv 4.0e6"))
                .find("tillotson_Ecv"),
            std::string::npos);
}

// One step: e' = e + q/m + P dt + (p/rho^2 + p'/rho'^2)(rho' - rho)/2 with
// p' = p(rho', e') of the law (the implicit equation solved to round-off,
// 1e-12 of the step's change), P dt the trapezoid stress work of the step the
// update reports; the stress-rate tally's work is the state's own (0).  A
// compression with shear at 2e4 /s over 1e-7 s, from a state at 1 GPa.
TEST(InternalEnergy, StepIsTheTrapezoidOfTheWork)
{
  const Material mat = rock();
  Atom a{1.05 * basalt.rho0, 0.0, 1.0e5, 2.0};
  a.p = tillotson(basalt, a.rho, a.e).p;
  a.S[3] = 1.0e8;
  Eigen::Matrix3d L = -1.0e4 * Eigen::Matrix3d::Identity();
  L(0, 1) = 2.0e4;
  const Atom before = a;
  const double q = 40.0, dt = 1e-7;
  const AtomUpdate u = step(mat, a, L, dt, q);
  ASSERT_EQ(u.invalid, nullptr);
  const double p1 = tillotson(basalt, u.rho, u.energy).p;
  EXPECT_DOUBLE_EQ(u.p, p1);
  const double expect = before.e + q / 2.0 + u.stress_work +
      0.5 * (before.p / (before.rho * before.rho) + p1 / (u.rho * u.rho)) * (u.rho - before.rho);
  EXPECT_NEAR(u.energy, expect, 1e-12 * std::fabs(u.energy - before.e));
  EXPECT_GT(u.stress_work, 0.0);    // (the shear does work on the stress it raises)
  EXPECT_EQ(u.work_stress_rate, 0.0);
  // the shear work is the trapezoid of S:D/rho_mid (the rates of the midpoint: the sums rho L over rho_mid)
  const double r_mid = 0.5 * (before.rho + u.rho);
  const Eigen::Matrix3d D = 0.5 * (L + L.transpose()) * before.rho / r_mid;
  const double power = 0.5 * (sym_from6(before.S) + sym_from6(u.S)).cwiseProduct(D).sum() / r_mid;
  EXPECT_NEAR(u.stress_work, power * dt, 1e-9 * std::fabs(power * dt));
}

// A uniform compression from rest at rho0, e = 0 by 10 % in N steps of the
// strengthless basalt: e along the compression against the isentrope
// de/drho = p(rho, e)/rho^2 integrated independently (RK4 in rho, 4000 steps:
// 1e-14 relative); the state update's e at the end is off by O(dt^2) -- the
// error falls by 4 per halving of the steps (3.9 or more asserted; first order
// would give 2) -- and within 1e-5 of e at N = 50.
TEST(InternalEnergy, CompressionFollowsTheIsentrope)
{
  const Material mat = rock("basalt_tillotson_fluid");
  const double strain_rate = 1.0e3, eta_end = 1.1;
  // the isentrope to rho_end
  auto f = [](double rho, double e) { return tillotson(basalt, rho, e).p / (rho * rho); };
  auto isentrope = [&](double rho_end) {
    const int n = 4000;
    const double hr = (rho_end - basalt.rho0) / n;
    double r = basalt.rho0, e = 0.0;
    for (int k = 0; k < n; k++) {
      const double k1 = f(r, e), k2 = f(r + hr / 2, e + hr / 2 * k1), k3 = f(r + hr / 2, e + hr / 2 * k2),
                   k4 = f(r + hr, e + hr * k3);
      e += hr / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
      r += hr;
    }
    return e;
  };
  const double e_ref = isentrope(eta_end * basalt.rho0);
  // d ln rho/dt = 3 strain_rate: rho(t) = rho0 exp(3 strain_rate t)
  const double T = std::log(eta_end) / (3.0 * strain_rate);
  double err[3];
  for (int j = 0; j < 3; j++) {
    const int N = 50 << j;
    const double dt = T / N;
    Atom a{basalt.rho0, 0.0, 0.0, 2.0};
    for (int k = 0; k < N; k++) {
      // (the summation density's increment: rho' = rho + 3 strain_rate rho dt, the continuity step's exactly)
      step(mat, a, -strain_rate * Eigen::Matrix3d::Identity(), dt);
    }
    // e of the isentrope at the density the steps reached
    const double e_at = isentrope(a.rho);
    err[j] = std::fabs(a.e - e_at);
    std::printf("N = %d: rho %.6f, e %.9e, isentrope %.9e\n", N, a.rho, a.e, e_at);
  }
  std::printf("errors %.3e %.3e %.3e: ratios %.2f %.2f\n", err[0], err[1], err[2], err[0] / err[1], err[1] / err[2]);
  EXPECT_LT(err[0], 1e-5 * e_ref);
  EXPECT_GT(err[0] / err[1], 3.9);
  EXPECT_GT(err[1] / err[2], 3.9);
}
