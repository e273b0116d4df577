// SPDX-License-Identifier: GPL-2.0-only
// The state update of one particle (physics/state_update.h), without LAMMPS:
// from the sums of a gradient pass to the new state, against the analytic
// results of homogeneous deformations.
#include "physics/laws/linear.h"
#include "physics/state_update.h"

#include "physics/voigt.h"
#include "physics/yield.h"

#include "particles.h"

#include <gtest/gtest.h>

#include <cmath>
#include <array>
#include <memory>
#include <random>
#include <vector>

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

using ssph_test::Sums;

AtomUpdate step(const Scheme &sc, const Material &mat, const Sums &s, double rho, const double *S, double dt,
                const StressModel *model = nullptr, double *state = nullptr)
{
  Plan plan = make_plan(sc, mat.has_strength());
  plan.damage = mat.fracture != nullptr;
  double eos[8] = {0.0, 0.0};
  AtomUpdate u{};
  const StressStage chain[1] = {{model, state}};
  update_atom(sc, plan, 3, dt, {&mat, 2.0, s.v, s.m, rho, 0.0, S, eos, chain, model ? 1 : 0}, u);
  return u;
}

}    // namespace

// Uniform compression at rate e (L = -e I): the sums of the step raise the
// summation density by d = 3 e dt rho, and rho' = rho + d (to fourth order in d/rho),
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
  const double r = rho * (1.0 + 3.0 * e * dt);
  EXPECT_NEAR(u.rho, r, 1e-14 * r);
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
  EXPECT_LT(std::fabs(u.work_stress_rate), 1e-9 * std::fabs(change));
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
// so a gradient sum seen through B = 2 I is halved; correction_rank says corrected.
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
  EXPECT_EQ(u.correction_rank, 3.0);
  // out of the limit (an eigenvalue 10 > 5): all or nothing, the uncorrected gradient
  Eigen::Matrix3d B = 2.0 * Eigen::Matrix3d::Identity();
  B(2, 2) = 10.0;
  const auto v = step(sc, mat, Sums(rho, D, B), rho, S0, dt);
  EXPECT_NEAR(v.S[3], 2.0 * 3.0e9 * 40.0 * dt, 1e-9 * 2.4e5);
  EXPECT_EQ(v.correction_rank, 0.0);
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
  EXPECT_EQ(u.work_stress_rate, 0.0);
}

// A stress model of the chain sees the trial stress and its state row, the
// stress it returns is the update's, and its work joins the stress-rate work.
TEST(StateUpdate, PlasticReturnIsCalledOnTheTrialStress)
{
  struct Halve : StressModel {
    mutable int calls = 0;
    mutable double *state = nullptr;
    mutable double trial_xy = 0.0;
    bool acts_on(const Material &) const override { return true; }
    double apply(StressPoint &at, double *row) const override
    {
      calls++;
      state = row;
      trial_xy = at.S[3];
      EXPECT_GT(at.mu, 0.0);
      for (int k = 0; k < 6; k++) at.S[k] *= 0.5;
      return 123.0;
    }
  } plastic;
  double row = 0.0;
  const Material mat = solid();
  Scheme sc;
  sc.correction = Correction::OFF;
  Eigen::Matrix3d D = Eigen::Matrix3d::Zero();
  D(0, 1) = D(1, 0) = 40.0;
  const double rho = 1000.0, dt = 1e-6;
  const double S0[6] = {0, 0, 0, 0, 0, 0};
  const auto elastic = step(sc, mat, Sums(rho, D), rho, S0, dt);
  const auto u = step(sc, mat, Sums(rho, D), rho, S0, dt, &plastic, &row);
  EXPECT_EQ(plastic.calls, 1);
  EXPECT_EQ(plastic.state, &row);
  EXPECT_EQ(u.work_stage[0], 123.0);
  EXPECT_EQ(plastic.trial_xy, elastic.S[3]);
  EXPECT_EQ(u.S[3], 0.5 * elastic.S[3]);
  // elastic, the budget closes (w = 0); halved, the stored shear energy is a quarter of the
  // elastic one E and the trapezoid stress power half of it: w = 123 + (1/4 - 1/2) E
  const double e_elastic = 2.0 * 2.0 * elastic.S[3] * elastic.S[3] / (4.0 * 3.0e9 * rho);
  EXPECT_NEAR(elastic.work_stress_rate, 0.0, 1e-12);
  EXPECT_NEAR(u.work_stress_rate, 123.0 - 0.25 * e_elastic, 1e-9 * 123.0);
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

// The force as the adjoint of the rates over a real step, per atom.  The pair
// force f_i = sum_j m_i m_j (F_i + F_j) grad_i W_ij does the work
// -sum_i v.f_i = sum_i m_i F_i : G_i (G_i the unnormalised sum of the
// gradient pass), so atom i's share of velocity Verlet's force work over a
// step with the chord velocity w is W_i = dt/2 m_i [F_i(n):G_i(x(n)) +
// F_i(n+1):G_i(x(n+1))] (the trapezoid).  Its internal energy changes by
// what fix ssph's total carries: the bulk energy m u(rho), the stress power
// of the deviatoric part (the change of the shear energy and the plastic
// work less the stress-rate work) and the porous EOS's irreversible work.
// The two must agree to third order in dt at every atom, the surface, a chain
// whose tip has an eigenvalue in the correction's taper band and an isolated
// pair included: the largest difference falls 8 times per halving of dt
// (bound 6; a second-order defect, as from the earlier density normalisation
// -- rho' = rho exp(-dt tr G), the rates and the force's moment matrix divided
// by rho(n) -- falls 4 times: planted back, each alone gives 3.9 to 4.0), and
// is far below the work itself.  Two materials: a linear elastic solid, and
// the paper's porous ice (Sirono's EOS, density-dependent moduli; its
// densities on both sides of rho0 compact and yield in tension) with a
// von Mises return (radial) that yields, its stresses on the yield surface,
// and a fluid (the pressure alone, whose force whole corrects too)
// (a yield that begins within a step has a kink in the stress there, a defect
// of second order at that step once; a run has a fixed number of them).  The
// paper's rates is not adjoint:
// its defect is of the order of the work itself.
namespace {
// the von Mises return at the material's yield strength (fix ssph/vonmises's, radial)
class RadialReturn : public StressModel {
 public:
  explicit RadialReturn(double mass) : mass_(mass) {}
  bool acts_on(const Material &mat) const override { return mat.yields(); }
  double apply(StressPoint &at, double *) const override
  {
    const auto r = von_mises_return(VonMisesForm::RADIAL, at.S_old, at.S,
                                    at.mat->yield_stress(at.rho, at.p), at.mu, at.rho);
    for (int k = 0; k < 6; k++) at.S[k] *= r.factor;
    yielded += r.factor < 1.0;
    last = mass_ * r.work;
    return last;
  }
  mutable int yielded = 0;
  mutable double last = 0.0;    // the plastic work of the last return

 private:
  double mass_;
};
}    // namespace

TEST(StateUpdate, ForceWorkEqualsStressPowerOverAStep)
{
  const double h = 1.3;
  const ssph::CubicSpline W(3, h);
  auto p = ssph_test::lattice_ball(3, 1.0, 2.6, 0.1, 5);
  for (const Eigen::Vector3d x : {Eigen::Vector3d(3.4, 0.1, 0.0), Eigen::Vector3d(4.5, 0.2, 0.1),
                                  Eigen::Vector3d(9.0, 0.0, 0.0), Eigen::Vector3d(9.9, 0.3, 0.0)})
    p.x.push_back(x);
  const std::size_t n = p.x.size(), tip = n - 3;
  // a linear elastic solid (rho0 = 1, K = 1, mu = 0.5), and the paper's porous
  // ice (Schaefer et al. 2007: K0 = 6e5 Pa, Sigma0 = 600 Pa, T0 = 6000 Pa)
  Material unit;
  unit.name = "unit";
  unit.rho0 = 1.0;
  unit.mu = 0.5;
  unit.eos = std::make_shared<LinearEos>(1.0, 1.0);
  const auto file = parse_material_file(
      "# UNITS: si\nmaterial ice\n  density 100.0\n  eos sirono\n  bulk_modulus 6.0e5\n  bulk_exponent 4.0\n"
      "  compressive_strength 600.0\n  compressive_exponent 6.0\n  tensile_strength 6000.0\n"
      "  tensile_exponent 5.0\n  solid_density 1000.0\n  shear_ratio 0.5\nend\n");
  const Material ice = make_material(file.materials.at("ice"));
  struct Case {
    const Material *mat;
    double rho0, stress;    // the scale of the densities (masses m = rho0) and of the stresses
    bool plastic;
    double dt;    // the largest step (the ice's: a strain of 5e-4 per step, 0.15 Y)
  };
  Material fluid = unit;    // without strength: the pressure alone
  fluid.name = "fluid";
  fluid.mu = 0.0;
  for (const Case &cs : {Case{&unit, 1.0, 0.05, false, 0.02}, Case{&ice, 100.0, 2e3, true, 0.005},
                         Case{&fluid, 1.0, 0.0, false, 0.02}}) {
    const Material &mat = *cs.mat;
    std::mt19937 gen(3);
    std::normal_distribution<double> g(0.0, 1.0);
    std::vector<Eigen::Vector3d> w(n);
    std::vector<double> rho(n);
    std::vector<std::array<double, 6>> S(n);
    for (std::size_t i = 0; i < n; i++) {
      w[i] = Eigen::Vector3d(g(gen), g(gen), g(gen)) * 0.1;
      rho[i] = cs.rho0 * (1.0 + 0.02 * g(gen));
      for (int k = 0; k < 3; k++) S[i][k] = cs.stress * g(gen);
      const double tr = (S[i][0] + S[i][1] + S[i][2]) / 3.0;
      for (int k = 0; k < 3; k++) S[i][k] -= tr;
      for (int k = 3; k < 6; k++) S[i][k] = cs.stress * g(gen);
      if (cs.plastic) {    // on the yield surface: a yield that begins within a step has a kink there
        const double f = mat.yield_stress(rho[i], 0.0) / std::sqrt(3.0 * second_invariant(S[i].data()));
        for (double &v : S[i]) v *= f;
      }
    }
    // the sums of the gradient pass at x (G with w, B) and the moment matrix of x (BF), masses rho0
    auto sums_at = [&](const std::vector<Eigen::Vector3d> &x, std::size_t i, double *row, double *moments) {
      ssph_test::Particles q{x, cs.rho0};
      Eigen::Matrix3d G, B;
      ssph_test::gradient_sums(q, w, W, i, G, B);
      for (int a = 0; a < 3; a++)
        for (int b = 0; b < 3; b++) row[Plan::G + 3 * a + b] = G(a, b);
      sym_to6(B, row + Plan::B);
      sym_to6(B, moments + Plan::BF);
      return G;
    };
    for (Correction c : {Correction::OFF, Correction::CONSISTENT, Correction::ANGULAR, Correction::WHOLE, Correction::RATES}) {
      Scheme sc;
      sc.correction = c;
      const Plan plan = make_plan(sc, mat.has_strength());
      RadialReturn ret(cs.rho0);
      double worst[3], work = 0.0, tip_rank = 3.0, irreversible = 0.0;
      for (int k = 0; k < 3; k++) {
        const double dt = cs.dt / (1 << k);
        std::vector<Eigen::Vector3d> mid(n), end(n);
        for (std::size_t i = 0; i < n; i++) {
          mid[i] = p.x[i] + 0.5 * dt * w[i];
          end[i] = p.x[i] + dt * w[i];
        }
        worst[k] = 0.0;
        for (std::size_t i = 0; i < n; i++) {
          double row0[16] = {}, mom0[12] = {}, rowm[16] = {}, momm[12] = {}, row1[16] = {}, mom1[12] = {};
          const Eigen::Matrix3d G0 = sums_at(p.x, i, row0, mom0), G1 = sums_at(end, i, row1, mom1);
          sums_at(mid, i, rowm, momm);
          // the EOS history of the state of step n (a porous EOS settles it at rho(n))
          double eos0[8] = {}, eos1[8] = {}, p0, c0;
          mat.eos->init_state(eos0);
          mat.eos->evaluate(rho[i], eos0, p0, c0);
          std::copy(eos0, eos0 + 8, eos1);
          const double m = cs.rho0;
          AtomUpdate before{}, after{};
          ret.last = 0.0;
          const StressStage chain[1] = {{&ret, nullptr}};
          update_atom(sc, plan, 3, 0.0, {&mat, m, row0, mom0, rho[i], p0, S[i].data(), eos0, nullptr, 0}, before);
          update_atom(sc, plan, 3, dt,
                      {&mat, m, rowm, mom1, rho[i], p0, S[i].data(), eos1, chain, cs.plastic ? 1 : 0}, after);
          ASSERT_EQ(after.invalid, nullptr);
          const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> F0(before.F), F1(after.F);
          const double Wi = 0.5 * dt * m * (F0.cwiseProduct(G0).sum() + F1.cwiseProduct(G1).sum());
          const auto e0 = elastic_energy(mat, m, rho[i], eos0, S[i].data()),
                     e1 = elastic_energy(mat, m, after.rho, eos1, after.S);
          // (the plastic work is in the stress-rate work and in the state, fix ssph/vonmises's)
          const double dE = e1.bulk - e0.bulk + e1.shear - e0.shear + after.work_eos -
              after.work_stress_rate + ret.last;
          worst[k] = std::max(worst[k], std::fabs(dE - Wi));
          if (k == 0) {
            work = std::max(work, std::fabs(Wi));
            irreversible += std::fabs(after.work_eos);
          }
          if (i == tip) tip_rank = after.correction_rank;
        }
      }
      std::printf("%s, correction %-10s: largest defect %.3e / %.3e / %.3e (ratios %.2f, %.2f) of the work %.3e; "
                  "chain tip's rank %.3f; irreversible work %.3g, yielding returns %d\n",
                  mat.name.c_str(), name(c), worst[0], worst[1], worst[2], worst[0] / worst[1], worst[1] / worst[2],
                  work, tip_rank, irreversible, ret.yielded);
      if (cs.plastic) EXPECT_GT(ret.yielded, 10);
      if (cs.mat == &ice) EXPECT_GT(irreversible, 1e-3 * work);
      if (c == Correction::RATES && mat.has_strength()) {    // (without strength rates is off)
        EXPECT_GT(worst[0], 1e-3 * work);
        continue;
      }
      EXPECT_GT(worst[0] / worst[1], 6.0);
      EXPECT_GT(worst[1] / worst[2], 6.0);
      EXPECT_LT(worst[0], 1e-3 * work);    // (measured 3e-5 to 1e-4; rates: 0.2 to 1)
      if (c != Correction::OFF && (mat.has_strength() || c == Correction::WHOLE)) {    // one of the tip's eigenvalues in the taper band
        EXPECT_GT(tip_rank, 0.0);
        EXPECT_LT(tip_rank, 1.0);
      }
    }
  }
}

// Damage scales what the forces feel (physics/stress_model.h): a model that
// holds D = 0.3 gives the force stress ((1 - D) S - p_D I)/rho^2 with p_D =
// (1 - D) p in tension and p in compression, at the set-up (dt = 0) and over
// a step; the stored S stays the intact one; the stress power and the
// stress-rate tally of a step at constant D are (1 - D) times the intact ones
// (the stored shear energy (1 - D) e_s and the power of (1 - D) S).  To
// round-off (1e-12 relative); without the scaling the force is 43 % off.
TEST(StateUpdate, DamageScalesTheForceStressAndItsEnergy)
{
  struct HeldDamage : StressModel {
    bool acts_on(const Material &) const override { return true; }
    double damage(const double *state) const override { return state[0]; }
    double apply(StressPoint &at, double *state) const override
    {
      at.damage = std::max(at.damage, state[0]);
      return 0.0;
    }
  };
  const auto model = std::make_shared<HeldDamage>();
  const HeldDamage &held = *model;
  Material mat = solid();
  mat.fracture = model;    // (the material's own model: the one that damages)
  Scheme sc;
  sc.correction = Correction::OFF;
  Eigen::Matrix3d L = Eigen::Matrix3d::Zero();
  L(0, 1) = L(1, 0) = 40.0;
  L(0, 0) = 5.0;
  const double S0[6] = {1e6, -4e5, -6e5, 2e6, 0.0, -3e5};
  for (double rho : {999.0, 1001.0}) {    // tension, compression
    for (double dt : {0.0, 1e-6}) {
      double intact_row = 0.0, damaged_row = 0.3;
      const auto u0 = step(sc, mat, Sums(rho, L), rho, S0, dt, &held, &intact_row);
      const auto u = step(sc, mat, Sums(rho, L), rho, S0, dt, &held, &damaged_row);
      EXPECT_EQ(u.damage, 0.3);
      const double r = u.rho, p = u.p, pD = p < 0.0 ? 0.7 * p : p;
      EXPECT_EQ(u.p, u0.p);
      for (int k = 0; k < 6; k++) EXPECT_EQ(u.S[k], u0.S[k]);    // the stored stress: intact
      const Eigen::Matrix3d want = (0.7 * sym_from6(u.S) - pD * Eigen::Matrix3d::Identity()) / (r * r);
      const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> F(u.F);
      EXPECT_LT((F - want).norm(), 1e-12 * want.norm()) << "rho " << rho << " dt " << dt;
      // (the rates of the sums rho L at the midpoint density)
      const Eigen::Matrix3d Dm = rho / (0.5 * (rho + r)) * 0.5 * (L + L.transpose());
      const double div = Dm.trace();
      const double power = 2.0 / r * (0.7 * sym_from6(u.S).cwiseProduct(Dm).sum() - pD * div);
      EXPECT_NEAR(u.power, power, 1e-12 * std::fabs(power));
      if (dt > 0.0) {
        EXPECT_NEAR(u.work_stress_rate, 0.7 * u0.work_stress_rate, 1e-9 * std::fabs(u0.work_stress_rate));
        EXPECT_GT(std::fabs(u0.work_stress_rate), 0.0);
      }
    }
  }
}
