// SPDX-License-Identifier: GPL-2.0-only
// The damage growth of physics/damage.h for one particle under a constant
// strain rate, against its exact solution (doc/fracture.md): with the
// activation times t_k of its n flaws, caps c_k = (k/n)^(1/3) and the
// integrated rate Y(t) = sum_j (t - t_j)^+/t_g,
//   D^(1/3)(t) = min[Y(t) - Y(t_1), c_K, min_{k<K} (c_k + Y(t) - Y(t_(k+1)))],
// K the flaws active at t.  The step activates each flaw where the strain,
// linear over the step, passes its threshold, and grows D^(1/3) piecewise
// between: for a strain linear in time it is exact at any step.
#include "physics/damage.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace {

const ssph::FlawSet flaws{20261223, 42, 1.0, 9.0, 5};    // kV = 1: Lambda = eps^9
const double t_g = 0.2;                                   // R_s/c_g

// the activation times at eps = t (edot = 1): Lambda_j^(1/m)
std::vector<double> activation_times()
{
  std::vector<double> t;
  for (int j = 1; j <= flaws.count; j++) t.push_back(std::pow(ssph::flaw_lambda(flaws.seed, flaws.id, j), 1.0 / flaws.m));
  return t;
}

double exact_root(double t)
{
  const auto tk = activation_times();
  auto Y = [&](double s) {
    double y = 0.0;
    for (double a : tk) y += std::max(0.0, s - a) / t_g;
    return y;
  };
  int K = 0;
  while (K < flaws.count && tk[K] < t) K++;
  if (K == 0) return 0.0;
  double x = std::min(Y(t) - Y(tk[0]), std::cbrt(static_cast<double>(K) / flaws.count));
  for (int k = 1; k < K; k++) x = std::min(x, std::cbrt(static_cast<double>(k) / flaws.count) + Y(t) - Y(tk[k]));
  return x;
}

// the largest error of D^(1/3) over the run with step dt, and the final D
double run(double dt, double &final_D)
{
  const double T = activation_times().back() + 1.0;
  auto s = ssph::damage_start(flaws);
  double err = 0.0, last = 0.0;
  const int n = static_cast<int>(std::lround(T / dt));
  for (int i = 1; i <= n; i++) {
    const double t = i * dt;
    const double D = ssph::damage_step(flaws, t - dt, t, 1.0 / t_g, dt, s);
    EXPECT_GE(D, last);    // damage never heals
    EXPECT_LE(D, static_cast<double>(s.active) / flaws.count * (1.0 + 1e-12));
    last = D;
    err = std::max(err, std::fabs(s.root - exact_root(t)));
  }
  final_D = last;
  return err;
}

}    // namespace

// No damage before the first flaw, D <= n_a/n, monotone, D = 1 at the end
// (every flaw active, long after the last), and D^(1/3) on the exact solution
// to rounding (1e-12 of its O(1) values) at steps from 1e-4 to 0.1 -- the last
// half the time between two activations (t = 0.70, 0.95, 1.03, 1.18, 1.20,
// t_g = 0.2), so several activations and caps fall within one step.  (An
// activation at the step's end, the first-order form, is 5e-4 off at dt = 1e-4
// and 0.15 at dt = 0.1: it fails.)
TEST(Damage, OneParticleOnTheExactGrowthAtAnyStep)
{
  const auto tk = activation_times();
  ASSERT_EQ(tk.size(), 5u);
  EXPECT_TRUE(std::is_sorted(tk.begin(), tk.end()));
  for (double dt : {1e-4, 1e-3, 0.01, 0.05, 0.1}) {
    double D;
    const double e = run(dt, D);
    std::printf("dt %g: max |x - exact| %.3e\n", dt, e);
    EXPECT_LT(e, 1e-12) << "dt " << dt;
    EXPECT_EQ(D, 1.0);
  }
  // before the first flaw: none
  auto s = ssph::damage_start(flaws);
  EXPECT_EQ(ssph::damage_step(flaws, 0.0, 0.99 * tk[0], 1.0 / t_g, 1e-3, s), 0.0);
  EXPECT_EQ(s.active, 0);
}

// Under compression or a falling strain no flaw activates, and D stays where
// it is unless flaws are already active (a crack, once running, keeps running:
// Benz & Asphaug's law has no arrest).
TEST(Damage, NoActivationWithoutTension)
{
  auto s = ssph::damage_start(flaws);
  EXPECT_EQ(ssph::damage_step(flaws, -0.5, -2.0, 1.0 / t_g, 0.1, s), 0.0);
  EXPECT_EQ(s.active, 0);
  const auto tk = activation_times();
  ssph::damage_step(flaws, tk[0] - 0.01, tk[0] + 0.01, 1.0 / t_g, 0.02, s);
  ASSERT_EQ(s.active, 1);
  const double x = s.root;
  EXPECT_NEAR(x, 0.5 * 0.02 / t_g, 1e-14);    // half the step past the threshold
  ssph::damage_step(flaws, tk[0] + 0.01, 0.0, 1.0 / t_g, 0.02, s);
  EXPECT_EQ(s.active, 1);
  EXPECT_NEAR(s.root, x + 0.02 / t_g, 1e-14);
}

// A step that starts above a flaw's threshold (a particle pre-stressed when
// the model first sees it) activates the flaw at the step's start, whether
// the strain then rises, holds or falls (not at its end, nor never).
TEST(Damage, AStepStartingAboveAThresholdActivatesAtItsStart)
{
  const auto tk = activation_times();
  for (double end : {tk[0] + 0.02, tk[0] + 0.01, tk[0] - 0.01, -0.1}) {
    auto s = ssph::damage_start(flaws);
    ssph::damage_step(flaws, tk[0] + 0.01, end, 1.0 / t_g, 0.02, s);
    EXPECT_EQ(s.active, 1) << "end " << end;
    EXPECT_NEAR(s.root, 0.02 / t_g, 1e-14) << "end " << end;
  }
}
