// SPDX-License-Identifier: GPL-2.0-only
// The specific internal energy e of the atoms of a material whose EOS has it
// (eos tillotson) in LAMMPS: e holds the work of the stress, checked against
// an independent time integral of the stress power; the heat of the viscous
// forces reaches the atoms (the ledger holds only what is owed until the next
// step), in every frame (Galilean invariance of each atom's share); the
// scene's errors.  The energy order of these scenes: test_energy_order.cpp;
// ranks and restarts: MPI4.InternalEnergyDoesNotDependOnTheRanksOrARestart.
#include "ssph_lammps.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

using ssph_test::Lmp;

namespace {

// the two spheres of the energy-order scenes (a = 0.15 m, R = 0.5 m, +-10 m/s
// plus the frame's velocity u) of material mat, with pair options; dt 1e-4 s
std::string pair_of(const char *mat, const char *options, const char *extra = "", double ux = 0.0,
                    double uy = 0.0, double uz = 0.0)
{
  char buf[2048];
  std::snprintf(buf, sizeof(buf),
                "pair_style ssph %s\npair_coeff * * %s/elastic.ssph %s %s h %.17g\n"
                "neighbor 0.03 bin\nneigh_modify every 1 delay 0 check yes\nfix state all ssph\n%s"
                "velocity all set %.17g %.17g %.17g sum yes units box\n"
                "timestep 1e-4\ncompute s all ssph/atom eint power\n"
                "compute P all reduce sum c_s[2]\nfix W all vector 1 c_P\n"
                "variable work equal trap(f_W)*dt\n"
                "variable heat equal f_state[1]\nvariable rate equal f_state[5]\nvariable ke equal f_state[6]\n"
                "variable internal equal f_state[7]\nvariable shear equal f_state[8]\n"
                "variable total equal f_state[10]\n",
                options, SSPH_POTENTIALS, mat, mat, 1.3 * 0.15 / std::sqrt(2.0), extra, ux, uy, uz);
  return ssph_test::two_spheres(0.15, 0.5, 10.0, 0.0) + buf;
}

}    // namespace

// Without viscosity e changes by the work of the stress alone: the ledger's
// internal energy sum m e (its bulk element; the shear element and the
// stress-rate tally are 0 for such atoms: their work is in e) equals the time
// integral of the stress power V sigma:L of compute ssph/atom power -- the
// trapezoid of fix vector's samples, an integral independent of the state
// update's trapezoids.  Each sample is the power of the step's new stress
// with the step's (midpoint) rates, half a step apart: the quadrature is
// first order in dt (its error halves per halving: 545, 273, 136 J at 0.1 s
// for dt 1e-4, 5e-5, 2.5e-5 s), so its Richardson extrapolation
// 2 W(dt/2) - W(dt) is compared.  The elastic pair (correction off) over 0.1 s (meet, press,
// part, ring) at dt 5e-5 and 2.5e-5 s: measured 1.5e-4 of the internal energy
// (bound 2e-3; the quadrature's own error is 0.34 of it at 2.5e-5 s).
// Planted: the shear work left out of e -- 2.8 of it.  (The yielding pair's
// state converges only at first order in dt -- the return to the yield
// surface of each step is -- and is not compared so; its energy is second
// order: EnergyOrder tillotson_plastic.)
TEST(InternalEnergy, IsTheWorkOfTheStress)
{
  double work[2], internal[2];
  for (int k = 0; k < 2; k++) {
    const double dt = 5e-5 / (1 << k);
    Lmp l;
    l.cmd(pair_of("ice_elastic_tillotson", "correction off viscosity off") + "timestep " + ssph_test::num(dt) + "\nrun " +
          std::to_string(static_cast<int>(std::lround(0.1 / dt))) + " post no");
    work[k] = l.variable("work");
    internal[k] = l.variable("internal");
    EXPECT_EQ(l.variable("rate"), 0.0);
    EXPECT_EQ(l.variable("shear"), 0.0);
    if (k == 0) EXPECT_GT(internal[k], 0.03 * l.variable("total"));
  }
  const double extrapolated = 2.0 * work[1] - work[0];
  std::printf("internal energy %.6g / %.6g J, integral of the stress power %.6g / %.6g J at dt 5e-5 / 2.5e-5 s: "
              "extrapolated %.6g, relative difference %.3g\n",
              internal[0], internal[1], work[0], work[1], extrapolated, (extrapolated - internal[1]) / internal[1]);
  EXPECT_LT(std::fabs(extrapolated - internal[1]), 2e-3 * internal[1]);
}

// With the standard viscosity the heat reaches the atoms' e: the ledger's
// heat element then holds only what the atoms are still owed (the first half
// of the last force's heat, dt/2 of its heat power: >= 0, small) -- after the
// contact (0.15 s), 0.005 J (dt/2 of a heat power of 100 W) against the
// 1.27 kJ the atoms took (e's sum less the stress work of compute ssph/atom
// power): 4e-6 of it, bound 1e-5.  Planted: the atoms owed the pair shares of
// the whole step without their own force's change of velocity (the heat's
// trapezoid broken: a sum that differs from the ledger's by O(dt^2) a step)
// -- the ledger holds -3.9 J, -3e-3 of it.
TEST(InternalEnergy, HeatReachesTheAtoms)
{
  Lmp l;
  l.cmd(pair_of("ice_elastic_tillotson", "viscosity standard") + "run 1500 post no");
  const double heat_in_e = l.variable("internal") - l.variable("work"), owed = l.variable("heat");
  std::printf("heat in e %.6g J (internal %.6g J, stress work %.6g J); owed %.3g J: %.3g of it\n", heat_in_e,
              l.variable("internal"), l.variable("work"), owed, owed / heat_in_e);
  EXPECT_GT(heat_in_e, 0.1 * l.variable("total"));
  EXPECT_GE(owed, 0.0);
  EXPECT_LT(owed, 1e-5 * heat_in_e);
}

// Each atom's share of the heat is Galilean invariant (half of each pair's
// heat, and its own force with its change of velocity): the same pair in a
// frame moving at (2, -1, 0.5) m/s has the same e at every atom after 800
// steps (contact, heating, ringing) to 1e-9 of the largest e (measured 4e-13;
// the frames' round-off differs) -- across a change of the step between two
// runs in contact (the two half steps of that force's kicks differ; fix
// ssph/adjust_dt changes it so on every step, but its step depends on the
// frame: the atoms' move), and the velocities changed by the same boost in
// both frames, then "run 0" before the run (each set-up force is not the
// last step's: the heat owed for it is set anew, not added).
// Planted: each atom owed -f_visc,i . v_i (its own viscous force's work,
// which sums to the same heat but depends on the frame) -- 0.51 of the
// largest e; the whole heat of a force over the step of its second kick
// (dt h_i + dt/2 fd_i . (w - v') with the step of the move) -- 3.4e-4; the
// set-up force's share added at each set-up -- 4.7e-4.
TEST(InternalEnergy, HeatIsGalileanInvariant)
{
  std::vector<double> e[2];
  for (int k = 0; k < 2; k++) {
    Lmp l;
    l.cmd(pair_of("ice_elastic_tillotson", "viscosity standard", "", 2.0 * k, -1.0 * k, 0.5 * k) +
          "run 0 post no\nrun 300 post no\ntimestep 7e-5\nvelocity all set 0.1 0 0 sum yes units box\n"
          "run 0 post no\nrun 500 post no");
    e[k] = l.gather("c_s", 2);
  }
  double largest = 0.0, diff = 0.0;
  for (std::size_t i = 0; i < e[0].size(); i += 2) {
    largest = std::max(largest, std::fabs(e[0][i]));
    diff = std::max(diff, std::fabs(e[0][i] - e[1][i]));
  }
  std::printf("largest e %.6g J/kg; moving frame differs by %.3g of it\n", largest, diff / largest);
  EXPECT_GT(largest, 100.0);
  EXPECT_LT(diff, 1e-9 * largest);
}

// A viscous run, then one without viscosity: the heat the atoms were owed
// reaches them once (the ledger's heat then 0 to round-off: 2e-13 J); planted:
// the owed heat kept after its deposit -- deposited again on each step, the
// ledger's heat -4.2e6 J after the viscous run.
TEST(InternalEnergy, HeatIsTakenOnce)
{
  Lmp l;
  l.cmd(pair_of("ice_elastic_tillotson", "viscosity standard") + "run 600 post no");
  const double owed = l.variable("heat");
  l.cmd("pair_style ssph viscosity off\npair_coeff * * " SSPH_POTENTIALS
        "/elastic.ssph ice_elastic_tillotson ice_elastic_tillotson h " +
        ssph_test::num(1.3 * 0.15 / std::sqrt(2.0)) + "\nrun 100 post no");
  std::printf("heat owed after the viscous run %.4g J, after 100 steps without viscosity %.4g J\n", owed,
              l.variable("heat"));
  EXPECT_GT(owed, 1e-3);
  EXPECT_LT(std::fabs(l.variable("heat")), 1e-12 * l.variable("total"));
}

// The errors of a scene: compute ssph/atom eint without a material of the
// internal energy; pair_style ssph sound_speed changed between runs of such a
// material once its e holds work (of the old moduli); not on a first run.
TEST(InternalEnergy, Errors)
{
  const std::string elastic = ssph_test::two_spheres(0.15, 0.5, 10.0, 0.0) +
      "pair_style ssph\npair_coeff * * " SSPH_POTENTIALS "/elastic.ssph ice_elastic ice_elastic h 0.14\n"
      "fix state all ssph\ncompute s all ssph/atom eint\nrun 0 post no\n";
  {
    Lmp l;
    const std::string msg = ssph_test::error_message(l, elastic);
    EXPECT_NE(msg.find("Compute ssph/atom eint needs a material whose EOS has the internal energy"), std::string::npos)
        << msg;
  }
  const std::string soften = pair_of("ice_elastic_tillotson", "viscosity standard") +
      "run 200 post no\npair_style ssph viscosity standard sound_speed 0.5\n"
      "pair_coeff * * " SSPH_POTENTIALS "/elastic.ssph ice_elastic_tillotson ice_elastic_tillotson h 0.14\n"
      "run 10 post no\n";
  {
    Lmp l;
    const std::string msg = ssph_test::error_message(l, soften);
    EXPECT_NE(msg.find("its internal energy holds the work of the moduli it had"), std::string::npos) << msg;
  }
  Lmp l;
  EXPECT_EQ(ssph_test::error_message(l, pair_of("ice_elastic_tillotson", "viscosity standard sound_speed 0.5") +
                                            "run 10 post no\n"),
            "");
}
