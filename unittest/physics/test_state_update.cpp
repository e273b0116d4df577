// The state update of one particle (physics/state_update.h), without LAMMPS:
// from the sums of a gradient pass to the new state, against the analytic
// results of homogeneous deformations.
#include "physics/state_update.h"

#include "physics/voigt.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

using namespace ssph;

namespace {

// a linear-elastic solid: rho0 = 1000, K = 9e9, mu = 3e9
Material solid(double mu = 3.0e9)
{
  Material m;
  m.name = "solid";
  m.rho0 = 1000.0;
  m.mu = mu;
  m.eos = std::make_shared<LinearEos>(m.rho0, 9.0e9);
  return m;
}

// the sums of a gradient pass of an atom of density rho whose neighbourhood
// sees the velocity gradient L and the moment matrix B (the pass sums rho G and rho B)
struct Sums {
  double v[16] = {}, m[12] = {};
  Sums(double rho, const Eigen::Matrix3d &L, const Eigen::Matrix3d &B = Eigen::Matrix3d::Identity())
  {
    for (int a = 0; a < 3; a++)
      for (int b = 0; b < 3; b++) v[Plan::G + 3 * a + b] = rho * L(a, b);
    sym_to6(rho * B, v + Plan::B);
    sym_to6(rho * B, m + Plan::BF);
    sym_to6(rho * B, m + Plan::BA);
  }
};

AtomUpdate step(const Scheme &sc, const Material &mat, const Sums &s, double rho, const double *S, double dt,
                PlasticityModel *plastic = nullptr)
{
  const Plan plan = make_plan(sc, mat.has_strength());
  double eos[max_eos_state] = {0.0, 0.0};
  AtomUpdate u{};
  update_atom(sc, plan, 3, dt, {&mat, 2.0, s.v, s.m, rho, 0.0, S, eos, plastic, 7}, u);
  return u;
}

}    // namespace

// Uniform compression at rate e (L = -e I): rho' = rho exp(3 e dt) exactly,
// the pressure of the linear EOS at rho', no deviatoric stress, and the force
// stress of a fluid -p I / rho^2.
TEST(StateUpdate, UniformCompression)
{
  const Material mat = solid();
  Scheme sc;
  sc.correction = Correction::OFF;
  const double rho = 1000.0, e = 50.0, dt = 1e-6;
  const double S0[6] = {0, 0, 0, 0, 0, 0};
  const auto u = step(sc, mat, Sums(rho, -e * Eigen::Matrix3d::Identity()), rho, S0, dt);
  ASSERT_EQ(u.invalid, nullptr);
  const double r = rho * std::exp(3.0 * e * dt);
  EXPECT_NEAR(u.rho, r, 1e-12 * r);
  EXPECT_NEAR(u.p, 9.0e9 * (r / 1000.0 - 1.0), 1e-9 * 9.0e9 * 3.0 * e * dt);
  for (double s : u.S) EXPECT_NEAR(s, 0.0, 1e-6);    // (a deviatoric rate of zero: round-off of 2 mu e dt ~ 1e6)
  EXPECT_NEAR(u.F[0], -u.p / (r * r), 1e-12 * u.p / (r * r));
  EXPECT_EQ(u.F[1], 0.0);
  EXPECT_NEAR(u.drho, (r - rho) / dt, 1e-12 * (r - rho) / dt);
}

// Pure shear (trace-free, symmetric L) with constant mu: S' = S + 2 mu D dt,
// and the stress-rate work is zero -- the stored shear energy changes by the
// trapezoid stress power exactly, (S' + S):(S' - S)/(4 mu rho) = (S' + S)/2 : D dt / rho.
// (The stress of one end of the step instead of the trapezoid in the power
// leaves m mu D:D dt^2 / rho: 1e-7 of the change here, above the bound 1e-9.)
TEST(StateUpdate, PureShearKeepsTheEnergyBudget)
{
  const Material mat = solid();
  Scheme sc;
  sc.correction = Correction::OFF;
  Eigen::Matrix3d D = Eigen::Matrix3d::Zero();
  D(0, 1) = D(1, 0) = 20.0;
  D(0, 0) = 5.0;
  D(1, 1) = -5.0;
  const double rho = 1000.0, dt = 1e-6;
  const double S0[6] = {1e6, -2e6, 1e6, 3e5, 0.0, -1e5};
  const auto u = step(sc, mat, Sums(rho, D), rho, S0, dt);
  const Eigen::Matrix3d expect = sym_from6(S0) + 2.0 * 3.0e9 * D * dt;
  EXPECT_LT((sym_from6(u.S) - expect).norm(), 1e-9 * expect.norm());
  const double change = 2.0 * ((sym_from6(u.S).squaredNorm() - sym_from6(S0).squaredNorm()) / (4.0 * 3.0e9 * rho));
  EXPECT_GT(std::fabs(change), 1e-3);
  EXPECT_LT(std::fabs(u.w_stress_rate), 1e-9 * std::fabs(change));
  EXPECT_NEAR(u.strain_rate, D.norm(), 1e-12 * D.norm());
  EXPECT_NEAR(u.rho, rho, 1e-12 * rho);    // trace-free: no compression
}

// Rigid rotation (antisymmetric L): S turns with the body, its invariants
// stay, no strain rate and no compression.
TEST(StateUpdate, RigidRotationTurnsTheStress)
{
  const Material mat = solid();
  Scheme sc;
  sc.correction = Correction::OFF;
  Eigen::Matrix3d W = Eigen::Matrix3d::Zero();
  W(0, 1) = -300.0;
  W(1, 0) = 300.0;
  const double rho = 1000.0, dt = 1e-4;
  const double S0[6] = {2e6, -1e6, -1e6, 5e5, 0.0, 0.0};
  const auto u = step(sc, mat, Sums(rho, W), rho, S0, dt);
  const Eigen::Matrix3d S = sym_from6(u.S), Sold = sym_from6(S0);
  EXPECT_NEAR(S.squaredNorm(), Sold.squaredNorm(), 1e-12 * Sold.squaredNorm());
  EXPECT_NEAR(S.determinant(), Sold.determinant(), 1e-10 * std::fabs(Sold.determinant()));
  const double angle = 2.0 * std::atan(0.5 * 300.0 * dt);    // the Cayley rotation of the step
  Eigen::Matrix3d Q = Eigen::Matrix3d::Identity();
  Q(0, 0) = Q(1, 1) = std::cos(angle);
  Q(1, 0) = std::sin(angle);
  Q(0, 1) = -std::sin(angle);
  EXPECT_LT((S - Q * Sold * Q.transpose()).norm(), 1e-9 * Sold.norm());
  EXPECT_EQ(u.strain_rate, 0.0);
  EXPECT_EQ(u.rho, rho);
}

// correction rates: L = G C with C = B^-1 (all eigenvalues within the limit),
// so a gradient sum seen through B = 2 I is halved; crank says corrected.
TEST(StateUpdate, RatesCorrectionInvertsTheMomentMatrix)
{
  const Material mat = solid();
  Scheme sc;
  sc.correction = Correction::RATES;
  Eigen::Matrix3d D = Eigen::Matrix3d::Zero();
  D(0, 1) = D(1, 0) = 40.0;
  const double rho = 1000.0, dt = 1e-6;
  const double S0[6] = {0, 0, 0, 0, 0, 0};
  const auto u = step(sc, mat, Sums(rho, D, 2.0 * Eigen::Matrix3d::Identity()), rho, S0, dt);
  EXPECT_NEAR(u.S[3], 2.0 * 3.0e9 * 20.0 * dt, 1e-9 * 1.2e5);
  EXPECT_EQ(u.crank, 3.0);
  // out of the limit (an eigenvalue 10 > 5): all or nothing, the uncorrected gradient
  Eigen::Matrix3d B = 2.0 * Eigen::Matrix3d::Identity();
  B(2, 2) = 10.0;
  const auto v = step(sc, mat, Sums(rho, D, B), rho, S0, dt);
  EXPECT_NEAR(v.S[3], 2.0 * 3.0e9 * 40.0 * dt, 1e-9 * 2.4e5);
  EXPECT_EQ(v.crank, 0.0);
}

// The set-up (dt = 0): nothing advances; the rates are those of the state.
TEST(StateUpdate, SetupAdvancesNothing)
{
  const Material mat = solid();
  Scheme sc;
  sc.correction = Correction::OFF;
  Eigen::Matrix3d L = Eigen::Matrix3d::Zero();
  L(0, 0) = -10.0;
  const double rho = 1100.0;
  const double S0[6] = {1e6, -5e5, -5e5, 0, 0, 0};
  const auto u = step(sc, mat, Sums(rho, L), rho, S0, 0.0);
  EXPECT_EQ(u.rho, rho);
  for (int k = 0; k < 6; k++) EXPECT_EQ(u.S[k], S0[k]);
  EXPECT_NEAR(u.drho, 10.0 * rho, 1e-12 * 1.1e4);
  EXPECT_NEAR(u.dS[0], 2.0 * 3.0e9 * (-10.0 + 10.0 / 3.0), 1e-12 * 4e10);
  EXPECT_EQ(u.w_stress_rate, 0.0);
}

// A plasticity model sees the trial stress, the stress it returns is the
// update's, and its plastic work joins the stress-rate work.
TEST(StateUpdate, PlasticReturnIsCalledOnTheTrialStress)
{
  struct Halve : PlasticityModel {
    int calls = 0, atom = -1;
    double trial_xy = 0.0;
    double plastic_return(int i, double *S, const double *, const StressPoint &at) override
    {
      calls++;
      atom = i;
      trial_xy = S[3];
      EXPECT_GT(at.mu, 0.0);
      for (int k = 0; k < 6; k++) S[k] *= 0.5;
      return 123.0;
    }
  } plastic;
  const Material mat = solid();
  Scheme sc;
  sc.correction = Correction::OFF;
  Eigen::Matrix3d D = Eigen::Matrix3d::Zero();
  D(0, 1) = D(1, 0) = 40.0;
  const double rho = 1000.0, dt = 1e-6;
  const double S0[6] = {0, 0, 0, 0, 0, 0};
  const auto elastic = step(sc, mat, Sums(rho, D), rho, S0, dt);
  const auto u = step(sc, mat, Sums(rho, D), rho, S0, dt, &plastic);
  EXPECT_EQ(plastic.calls, 1);
  EXPECT_EQ(plastic.atom, 7);
  EXPECT_EQ(plastic.trial_xy, elastic.S[3]);
  EXPECT_EQ(u.S[3], 0.5 * elastic.S[3]);
  // elastic, the budget closes (w = 0); halved, the stored shear energy is a quarter of the
  // elastic one E and the trapezoid stress power half of it: w = 123 + (1/4 - 1/2) E
  const double e_elastic = 2.0 * 2.0 * elastic.S[3] * elastic.S[3] / (4.0 * 3.0e9 * rho);
  EXPECT_NEAR(elastic.w_stress_rate, 0.0, 1e-12);
  EXPECT_NEAR(u.w_stress_rate, 123.0 - 0.25 * e_elastic, 1e-9 * 123.0);
}

// The guard: a non-finite sum makes the density invalid and names it.
TEST(StateUpdate, NonFiniteGradientIsInvalid)
{
  const Material mat = solid();
  Scheme sc;
  Eigen::Matrix3d L = Eigen::Matrix3d::Zero();
  L(2, 2) = NAN;
  const double S0[6] = {0, 0, 0, 0, 0, 0};
  const auto u = step(sc, mat, Sums(1000.0, L), 1000.0, S0, 1e-6);
  ASSERT_NE(u.invalid, nullptr);
  EXPECT_STREQ(u.invalid, "density");
}
