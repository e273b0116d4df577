// SPDX-License-Identifier: GPL-2.0-only
// The energy of bodies that meet and part is second order in the time step,
// in every mode whose force is the adjoint of its rates (off, consistent,
// angular), on an elastic, a porous and a plastic scene, without viscosity,
// with the dissipative forces, with fracture, and with Tillotson's EOS of the
// internal energy (elastic and yielding, with the viscosity's heat).
#include "ssph_lammps.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

using ssph_test::Lmp;

namespace {

struct Scene {
  const char *name;
  const char *file, *material;
  double a, vx, dt, tend;
  const char *extra;    // what the scene adds (a plasticity fix)
  const char *options = "viscosity off";    // of pair_style ssph
};

// two spheres of radius 0.5 m at +-vx (scenes/two_spheres.lmp), h = 1.3 a/sqrt(2)
const Scene scenes[] = {
    // c_L = 100 m/s: they meet, ring and part by 0.15 s
    {"elastic", "elastic.ssph", "ice_elastic", 0.15, 5.0, 4e-4, 0.2, ""},
    // the paper's porous ice (Sirono's EOS, density-dependent strengths):
    // compaction, then the bodies stick
    {"porous", "ice.ssph", "ice", 0.2235, 10.0, 2e-4, 0.3, "fix yield all ssph/vonmises form radial\n"},
    // linear EOS with von Mises (the paper's Benz return): yielding contact
    {"plastic", "ice.ssph", "ice_plastic", 0.2235, 10.0, 2e-4, 0.3, "fix yield all ssph/vonmises\n"},
    // without strength (the pressure alone; every correction mode is the same)
    {"fluid", "elastic.ssph", "ice_fluid", 0.15, 5.0, 4e-4, 0.1, ""},
    // the elastic scene with the dissipative forces: the standard viscosity and
    // the artificial stress, whose work fix ssph tallies (heat, element 1; work, 2)
    {"dissipative", "elastic.ssph", "ice_elastic", 0.15, 5.0, 4e-4, 0.2, "",
     "viscosity standard artificial_stress 0.3 4 0.106"},
    // the elastic scene with tensile fracture (fracture weibull): the spheres
    // crack where they part, the tally of the released energy (fracture) closes the budget
    {"fracture", "elastic.ssph", "ice_brittle", 0.15, 5.0, 4e-4, 0.2, ""},
    // the same with the non-local strain (nonlocal_radius 0.45 m): the average
    // fix ssph takes between the steps, run on at its rate through the next
    {"fracture_nonlocal", "elastic.ssph", "ice_brittle_nonlocal", 0.15, 5.0, 4e-4, 0.2, ""},
    // Tillotson's EOS of the internal energy (ice_elastic_tillotson) with the
    // standard viscosity: the total is kinetic + internal energy (the heat and
    // the stress work are the atoms' own), the impact at 10 m/s heating the
    // atoms to e ~ 500 J/kg, whose pressure (a + b) rho e is a tenth of the
    // elastic one; steps from 1e-4 s (Courant 0.07): from 2e-4 s the
    // consistent mode is not yet asymptotic (3.39, 4.13, 3.97 per halving;
    // the linear EOS's scene at the same speed 4.04, 4.07)
    {"tillotson", "elastic.ssph", "ice_elastic_tillotson", 0.15, 10.0, 1e-4, 0.15, "", "viscosity standard"},
    // the same yielding (von Mises with the chain's pressure of the predicted e)
    {"tillotson_plastic", "elastic.ssph", "ice_plastic_tillotson", 0.15, 10.0, 1e-4, 0.15,
     "fix yield all ssph/vonmises\n", "viscosity standard"},
    // P-alpha porosity on the Tillotson matrix (ice_porous_palpha): the pores
    // crush from 600 Pa on, the matter at the contact fully compacts
    // (1.2e5 Pa), the compaction's work in e
    {"palpha", "elastic.ssph", "ice_porous_palpha", 0.15, 10.0, 1e-4, 0.15, "", "viscosity standard"},
};

// fix ssph's conserved total E(t) - E(0) over the impact energy, sampled every
// 0.01 s up to tend: its largest magnitude and its last value; jitter (m)
// displaces every atom at random first
struct EnergyRun {
  double largest, last;
};
EnergyRun energy_run(const Scene &s, const char *mode, double dt, double tend, double jitter = 0.0)
{
  Lmp l;
  l.cmd(ssph_test::two_spheres(s.a, 0.5, s.vx, 0.0));
  char buf[4096], move[256] = "";
  if (jitter > 0.0)
    std::snprintf(move, sizeof(move), "displace_atoms all random %.17g %.17g %.17g 4321 units box\n", jitter, jitter,
                  jitter);
  std::snprintf(buf, sizeof(buf),
                "%spair_style ssph correction %s %s\npair_coeff * * %s/%s %s %s h %.17g\n"
                "neighbor %.17g bin\nneigh_modify every 1 delay 0 check yes\nfix state all ssph\n%s"
                "timestep %.17g\nvariable etot equal f_state[10]\nvariable kin equal ke\n"
                "thermo_style custom step ke v_etot\nrun 0 post no\n",
                move, mode, s.options, SSPH_POTENTIALS, s.file, s.material, s.material, 1.3 * s.a / std::sqrt(2.0),
                0.2 * s.a, s.extra, dt);
  l.cmd(buf);
  const double e0 = l.variable("etot"), k0 = l.variable("kin");
  const int every = static_cast<int>(std::lround(0.01 / dt)), chunks = static_cast<int>(std::lround(tend / 0.01));
  EnergyRun r{0.0, 0.0};
  for (int c = 0; c < chunks; c++) {
    l.cmd("run " + std::to_string(every) + " post no");
    r.last = (l.variable("etot") - e0) / k0;
    r.largest = std::max(r.largest, std::fabs(r.last));
  }
  return r;
}

double largest_energy_error(const Scene &s, const char *mode, double dt)
{
  return energy_run(s, mode, dt, s.tend).largest;
}

class EnergyOrder : public ::testing::TestWithParam<std::tuple<int, const char *>> {};

}    // namespace

// Three steps, each half the last (the largest at a Courant factor of about
// 0.3 for the elastic scene, 0.15 for the others): the largest energy error
// falls 3.5 times or more per halving (second order gives 4, first order 2;
// measured 3.7 to 4.6; the Tillotson and P-alpha scenes 3.97 to 4.20).  Before the continuity step was made exact for its
// right-hand side (rho exp(-dt tr G), off by d^2/(2 rho) per step) and the
// force's operator took its own configuration's density, the same runs fell
// 2.0 times per halving (1.95 to 2.04 on the elastic and porous scenes), with
// errors 5 to 30 times larger.  The dissipative scene's heat and work tallies
// are the trapezoids of the step as well (fix ssph pairs the force of x(n+1)
// with v(n+1/2) and v(n+3/2)); tallied with v(n+1/2) alone they fell 1.98.
TEST_P(EnergyOrder, SecondOrderInTheStep)
{
  const Scene &s = scenes[std::get<0>(GetParam())];
  const char *mode = std::get<1>(GetParam());
  double e[3];
  for (int k = 0; k < 3; k++) e[k] = largest_energy_error(s, mode, s.dt / (1 << k));
  std::printf("%s scene, correction %s: largest energy error %.3e / %.3e / %.3e of the impact energy at dt "
              "%g / %g / %g s: ratios %.2f, %.2f\n",
              s.name, mode, e[0], e[1], e[2], s.dt, s.dt / 2, s.dt / 4, e[0] / e[1], e[1] / e[2]);
  EXPECT_GT(e[0], 1e-7);    // the error is the step's, far above round-off
  EXPECT_GT(e[0] / e[1], 3.5);
  EXPECT_GT(e[1] / e[2], 3.5);
  EXPECT_LT(e[0], 2e-3);
}

// the pressure alone (ice_fluid, linear EOS): the continuity step and the
// pressure force; measured 3.98, 4.00 (before: first order)
TEST(EnergyOrderFluid, SecondOrderInTheStep)
{
  double e[3];
  for (int k = 0; k < 3; k++) e[k] = largest_energy_error(scenes[3], "off", scenes[3].dt / (1 << k));
  std::printf("fluid scene: largest energy error %.3e / %.3e / %.3e: ratios %.2f, %.2f\n", e[0], e[1], e[2],
              e[0] / e[1], e[1] / e[2]);
  EXPECT_GT(e[0], 1e-7);
  EXPECT_GT(e[0] / e[1], 3.5);
  EXPECT_GT(e[1] / e[2], 3.5);
}

INSTANTIATE_TEST_SUITE_P(Scenes, EnergyOrder,
                         ::testing::Combine(::testing::Values(0, 1, 2, 4, 5, 6, 7, 8, 9),
                                            ::testing::Values("off", "consistent", "angular")),
                         [](const ::testing::TestParamInfo<EnergyOrder::ParamType> &p) {
                           return std::string(scenes[std::get<0>(p.param)].name) + "_" + std::get<1>(p.param);
                         });

// correction whole (the whole stress through angular's operator, with the
// corrected continuity equation d ln rho/dt = -tr(Q G R)): its force is the
// adjoint of its rates over a step (StateUpdate.ForceWorkEqualsStressPowerOverAStep)
// and its faces are exact, but where the ringing spheres part under tension
// its motion is unstable to round-off.  Measured on the elastic scene: while
// the bodies press (to 0.06 s) the energy error falls 4.00 times per halving
// from 2e-4 to 2.5e-5 s; to the parting (0.12 s) the largest error is 7.8e-3,
// 5.4e-3, 1.2e-4 and 1.6e-5 of the impact energy; afterwards the error at 5e-5
// and 2.5e-5 s is 1e-5 to 4e-4 without a trend (scripts/energy_order.py
// --mode whole), and moving every particle by
// 1e-10 of the spacing changes it by as much (1.5e-4 at 0.22 s; 5.1e-5 when
// the 0.22 s are one run, not runs of 0.01 s: round-off alone moves it),
// where angular's changes by 2.6e-13.  Asserted: the pressing phase second order (ratio 3.5),
// and after the parting the perturbation's effect at least 1e-6 of the impact
// energy in whole and below 1e-8 in angular (doc/schemes.md, "Free surfaces
// and the pressure").
TEST(WholeStress, SecondOrderWhilePressingUnstableAfterParting)
{
  const Scene &s = scenes[0];
  auto energy_error = [&](const char *mode, double dt, double tend, double jitter) {
    return energy_run(s, mode, dt, tend, jitter).last;
  };
  double press[3];
  for (int k = 0; k < 3; k++) press[k] = energy_error("whole", 2e-4 / (1 << k), 0.06, 0.0);
  const double jit = 1e-10 * s.a;
  const double whole = energy_error("whole", 5e-5, 0.22, jit) - energy_error("whole", 5e-5, 0.22, 0.0);
  const double angular = energy_error("angular", 5e-5, 0.22, jit) - energy_error("angular", 5e-5, 0.22, 0.0);
  std::printf("correction whole: energy error at 0.06 s %.3e / %.3e / %.3e (ratios %.2f, %.2f); a perturbation of "
              "1e-10 dx moves it at 0.22 s by %.3g (whole), %.3g (angular)\n",
              press[0], press[1], press[2], press[0] / press[1], press[1] / press[2], whole, angular);
  EXPECT_GT(press[0] / press[1], 3.5);
  EXPECT_GT(press[1] / press[2], 3.5);
  EXPECT_GT(std::fabs(whole), 1e-6);
  EXPECT_LT(std::fabs(angular), 1e-8);
}
