// SPDX-License-Identifier: GPL-2.0-only
// Bad input gives a LAMMPS error that names the problem.
#include "ssph_lammps.h"

#include "fix_ssph.h"
#include "ssph_host.h"
#include "modify.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <cstring>
#include <limits>
#include <map>
#include <sstream>
#include <vector>
#include <fstream>
#include <string>

using ssph_test::error_message;
using ssph_test::Lmp;

namespace {

const std::string MAT = SSPH_POTENTIALS "/elastic.ssph";

const std::string box = ssph_test::one_atom_box();

// the one-atom box with pair ssph (elastic ice, h = 0.1 m: signal-time limit h/c_L = 1e-3 s) and fix ssph
std::string one_particle()
{
  return box + "pair_style ssph\npair_coeff * * " + MAT +
      " ice_elastic ice_elastic h 0.1\nneighbor 0.02 nsq\nfix s all ssph\n";
}

std::string write_file(const std::string &name, const std::string &text)
{
  std::ofstream(name) << text;
  return name;
}

#define EXPECT_ERROR(lines, substring)                                         \
  do {                                                                         \
    Lmp l;                                                                     \
    const std::string msg = error_message(l, std::string(box) + (lines));      \
    EXPECT_NE(msg.find(substring), std::string::npos) << "message: " << msg;   \
  } while (0)

}    // namespace

TEST(Errors, PairStyleKeywords)
{
  EXPECT_ERROR("pair_style ssph colour red",
               "Unknown pair style ssph keyword colour (the keywords: correction, correction_limit, viscosity, "
               "artificial_stress, sound_speed)");
  EXPECT_ERROR("pair_style ssph viscosity", "Illegal pair_style ssph viscosity command: missing argument");
  EXPECT_ERROR("pair_style ssph viscosity loud", "Unknown pair style ssph viscosity mode loud");
  EXPECT_ERROR("pair_style ssph correction maybe", "Unknown pair style ssph correction mode maybe");
  EXPECT_ERROR("pair_style ssph correction_limit 0.5", "correction_limit must be > 1");
  EXPECT_ERROR("pair_style ssph artificial_stress 0.3 4",
               "Illegal pair_style ssph artificial_stress command: missing argument");
  EXPECT_ERROR("pair_style ssph artificial_stress -0.3 4 0.1", "artificial_stress eps must be > 0 (or use off)");
  EXPECT_ERROR("pair_style ssph artificial_stress 0.3 0 0.1", "exponent n must be in 1..16");
  EXPECT_ERROR("pair_style ssph artificial_stress 0.3 4.5 0.1", "Expected integer");
  EXPECT_ERROR("pair_style ssph artificial_stress 0.3 4 0", "spacing dp must be > 0");
  // the spacing must lie inside the kernel support 2h, or W(dp) = 0
  EXPECT_ERROR("pair_style ssph artificial_stress 0.3 4 0.5\npair_coeff * * " + MAT +
                   " ice_elastic ice_elastic h 0.1\nfix s all ssph\nrun 0",
               "artificial_stress spacing 0.5 lies outside the kernel support 0.2");
}

TEST(Errors, PairCoeff)
{
  EXPECT_ERROR("pair_style ssph\npair_coeff * * " + MAT + " ice_elastic h 0.1",
               "Incorrect args for pair coefficients");
  EXPECT_ERROR("pair_style ssph\npair_coeff 1 2 " + MAT + " ice_elastic ice_elastic h 0.1",
               "Pair_coeff must start with * * for pair style ssph");
  EXPECT_ERROR("pair_style ssph\npair_coeff * * no_such_file.ssph ice_elastic ice_elastic h 0.1",
               "Cannot open SSPH material file no_such_file.ssph");
  EXPECT_ERROR("pair_style ssph\npair_coeff * * " + MAT + " ice_elastic granite h 0.1",
               "Material granite not found in SSPH material file");
  EXPECT_ERROR("pair_style ssph\npair_coeff * * " + MAT + " ice_elastic granite h 0.1", "(it has: gray_plate, ice_brittle, ice_brittle_nonlocal, ice_brittle_nonlocal_b, ice_elastic, ice_elastic_tillotson, ice_fluid, ice_plastic_tillotson, ice_porous_palpha, ice_solid)");
  EXPECT_ERROR("pair_style ssph\npair_coeff * * " + MAT + " ice_elastic ice_elastic h 0.1 0.2 0.3",
               "Keyword h needs 1 or 2 smoothing lengths, got 3");
  EXPECT_ERROR("pair_style ssph\npair_coeff * * " + MAT + " ice_elastic ice_elastic h -0.1",
               "Smoothing length h must be > 0");
  EXPECT_ERROR("pair_style ssph\npair_coeff * * " + MAT + " ice_elastic ice_elastic smooth 0.1",
               "Expected keyword h");
}

TEST(Errors, MaterialFile)
{
  const std::string neg = write_file("ssph_test_negative.ssph",
      "# UNITS: si\nmaterial bad\n density 100\n eos linear\n bulk_modulus -6e5\nend\n");
  EXPECT_ERROR("pair_style ssph\npair_coeff * * " + neg + " bad bad h 0.1",
               "line 5: material bad: bulk_modulus must be > 0");
  const std::string miss = write_file("ssph_test_missing.ssph",
      "# UNITS: si\nmaterial bad\n density 100\n bulk_modulus 6e5\nend\n");
  EXPECT_ERROR("pair_style ssph\npair_coeff * * " + miss + " bad bad h 0.1", "missing 'eos'");
  // the UNITS: tag is checked by LAMMPS's utils::open_potential, which the
  // pair uses to open the file (a plain fopen would let this file through)
  const std::string units = write_file("ssph_test_units.ssph",
      "# UNITS: cgs\nmaterial bad\n density 0.1\n eos linear\n bulk_modulus 6e6\nend\n");
  EXPECT_ERROR("pair_style ssph\npair_coeff * * " + units + " bad bad h 0.1",
               "requires cgs units but si units are in use");
  const std::string nounits = write_file("ssph_test_nounits.ssph",
      "# a file without units\nmaterial bad\n density 0.1\n eos linear\n bulk_modulus 6e6\nend\n");
  EXPECT_ERROR("pair_style ssph\npair_coeff * * " + nounits + " bad bad h 0.1",
               "must state the unit system");
  for (auto f : {neg, miss, units, nounits}) std::remove(f.c_str());
}

TEST(Errors, MissingStateFixAndPair)
{
  EXPECT_ERROR("pair_style ssph\npair_coeff * * " + MAT + " ice_elastic ice_elastic h 0.1\nrun 0",
               "Pair style ssph requires fix ssph");
  EXPECT_ERROR("pair_style zero 1.0\npair_coeff * *\nfix s all ssph\nrun 0",
               "Fix ssph requires pair style ssph");
  EXPECT_ERROR("fix s all ssph extra", "Illegal fix ssph command: unknown keyword extra");
  EXPECT_ERROR("pair_style ssph\npair_coeff * * " + MAT + " ice_elastic ice_elastic h 0.1\n"
               "fix s all ssph\nfix t all ssph\nrun 0", "There must be only one fix ssph");
  // fix ssph integrates a dynamic run: no minimize; its internal compute (the gradient pass) stays
  EXPECT_ERROR("pair_style ssph\npair_coeff * * " + MAT + " ice_elastic ice_elastic h 0.1\n"
               "fix s all ssph\nminimize 0 0 10 10", "Fix ssph does not support minimize");
  // a deforming box: the ghosts' chord velocities would miss the box's rate (a
  // compressed periodic block keeps its mean density: the seam expands as the
  // interior compresses)
  {
    Lmp l;
    const std::string msg = error_message(
        l, "units si\nboundary p p p\natom_style atomic\natom_modify map array\n"
           "region b block 0 1 0 1 0 1 units box\ncreate_box 1 b\ncreate_atoms 1 single 0.5 0.5 0.5 units box\n"
           "mass 1 1.0\npair_style ssph\npair_coeff * * " + MAT + " ice_elastic h 0.1\n"
           "fix s all ssph\nfix d all deform 1 x scale 0.9\nrun 0");
    EXPECT_NE(msg.find("Fix ssph does not support fix deform"), std::string::npos) << msg;
  }
  EXPECT_ERROR("pair_style ssph\npair_coeff * * " + MAT + " ice_elastic ice_elastic h 0.1\n"
               "fix s all ssph\nuncompute s_gradient\nrun 0", "Fix ssph s: its compute s_gradient was deleted");
  EXPECT_ERROR("compute g all ssph/gradient nofix", "Compute ssph/gradient is internal to fix ssph");
  // the stored energies of the global vector need the pair's materials: known after a run's set-up
  EXPECT_ERROR("pair_style ssph\npair_coeff * * " + MAT + " ice_elastic ice_elastic h 0.1\n"
               "fix s all ssph\nvariable e equal f_s[6]\nprint \"$e\"", "Fix ssph energies or state are used before a run");
}

TEST(Errors, AdjustDtAndCompute)
{
  EXPECT_ERROR("fix d all ssph/adjust_dt", "Illegal fix ssph/adjust_dt command: missing argument");
  EXPECT_ERROR("fix d all ssph/adjust_dt 2.0", "Courant factor must be in (0,1]");
  EXPECT_ERROR("fix d all ssph/adjust_dt 0.3 speed 2", "Unknown fix ssph/adjust_dt keyword speed");
  EXPECT_ERROR("pair_style zero 1.0\npair_coeff * *\nfix d all ssph/adjust_dt 0.3\nrun 0",
               "Fix ssph/adjust_dt requires pair style ssph");
  EXPECT_ERROR("fix s all ssph\ncompute c all ssph/atom temperature", "Unknown compute ssph/atom quantity temperature");
  // a compute defined before fix ssph: its names are checked at the run's set-up
  EXPECT_ERROR("pair_style ssph\npair_coeff * * " + MAT + " ice_elastic ice_elastic h 0.1\ncompute c all ssph/atom rho tmp\n"
               "fix s all ssph\nrun 0 post no", "Unknown compute ssph/atom quantity tmp");
  EXPECT_ERROR("compute c all ssph/atom", "Illegal compute ssph/atom command: missing argument");
  // units whose force is not mass x distance / time^2 (metal: eV/A with g/mol, A, ps)
  {
    Lmp l;
    const std::string msg = error_message(l, "units metal\nregion box block 0 1 0 1 0 1 units box\n"
                                          "create_box 1 box\ncreate_atoms 1 single 0.5 0.5 0.5 units box\n"
                                          "mass 1 1\npair_style ssph\npair_coeff * * " +
                                          write_file("ssph_test_metal.ssph",
                                                     "# UNITS: metal\nmaterial m\n density 2.7\n eos linear\n"
                                                     " bulk_modulus 7e5\nend\n") +
                                          " m h 0.1\nfix s all ssph\nrun 0");
    EXPECT_NE(msg.find("Pair style ssph requires units in which force = mass x distance / time^2 (si, cgs, "
                       "lj, micro, nano), not units metal"), std::string::npos) << msg;
  }
}

// A scene that misses what its materials need, or whose neighbour skin
// cannot keep the lists, gets a WARNING that names the material or the skin.
TEST(Warnings, MissingModelAndSkin)
{
  using ssph_test::warnings_of;
  const std::string ice = SSPH_POTENTIALS "/ice.ssph";
  const std::string base = std::string(box) + "create_atoms 2 single 0.55 0.5 0.5 units box\nneighbor 0.02 nsq\n";
  // every Sirono material has a yield strength: outside fix ssph/vonmises it stays elastic
  auto w = warnings_of(base + "pair_style ssph\npair_coeff * * " + ice + " ice ice_600_600 h 0.1\n"
                       "group two type 2\nfix s all ssph\nfix y two ssph/vonmises\nrun 0 post no");
  EXPECT_NE(w.find("WARNING: Fix ssph: material ice has a yield strength, but 1 of its atoms are in no plasticity fix"),
            std::string::npos) << w;
  EXPECT_EQ(w.find("ice_600_600 has a yield"), std::string::npos) << w;
  // with the fix on all atoms: no warning; the reverse: the fix on atoms without strength
  w = warnings_of(base + "pair_style ssph\npair_coeff * * " + ice + " ice ice_600_600 h 0.1\n"
                  "fix s all ssph\nfix y all ssph/vonmises\nrun 0 post no");
  EXPECT_EQ(w.find("yield strength"), std::string::npos) << w;
  w = warnings_of(base + "pair_style ssph\npair_coeff * * " + MAT + " ice_elastic ice_fluid h 0.1\n"
                  "fix s all ssph\nfix y all ssph/vonmises\nrun 0 post no");
  EXPECT_NE(w.find("Fix y ssph/vonmises: no atom of group all has a material it acts on (a material with a strength law)"),
            std::string::npos) << w;
  // the SI default skin (1 mm) against h = 0.1 m
  w = warnings_of(std::string(box) + "pair_style ssph\npair_coeff * * " + MAT +
                  " ice_elastic ice_elastic h 0.1\nneighbor 0.001 nsq\nfix s all ssph\nrun 0 post no");
  EXPECT_NE(w.find("WARNING: Fix ssph: the neighbor skin 0.001 is tiny against the smoothing length h = 0.1"), std::string::npos) << w;
  // a skin of 0.15 h, but a particle that moves 0.1 h per step: new lists every step
  w = warnings_of(std::string(box) + "pair_style ssph\npair_coeff * * " + MAT +
                  " ice_elastic ice_elastic h 0.1\nneighbor 0.015 nsq\nneigh_modify every 1 delay 0 check yes\n"
                  "fix s all ssph\nvelocity all set 1 0 0\ntimestep 0.01\nrun 20 post no\nrun 110 post no");
  EXPECT_EQ(w.find("skin 0.015 is tiny"), std::string::npos) << w;
  EXPECT_NE(w.find("WARNING: Fix ssph: the neighbor lists were rebuilt on each of the last 100 steps"), std::string::npos) << w;
}

// The guard: a state that turns non-finite (or a density non-positive) stops
// the run at that step, naming the atom and the quantity.  A light particle
// (1 kg) beside one of 1e308 kg at 1 m/s: the sum of its gradient pass
// overflows, so the density step's x = d/rho is -inf when they part (the
// continuity's positive factor 1/(1 - x + x^2 - x^3) is 0) and +inf when they
// approach, in the first step.  Without the guard the density 0 passed, the forces turned infinite a
// step later.
TEST(Errors, GuardStopsAtTheFirstInvalidState)
{
  const std::string pair = "units si\nboundary f f f\natom_style atomic\natom_modify map array\n"
                           "region box block -1 1 -1 1 -1 1 units box\ncreate_box 2 box\n"
                           "create_atoms 1 single 0 0 0 units box\ncreate_atoms 2 single 0.1 0 0 units box\n"
                           "mass 1 1e308\nmass 2 1\npair_style ssph\npair_coeff * * " + MAT +
                           " ice_elastic ice_elastic h 0.1\nneighbor 0.05 nsq\nfix state all ssph\ntimestep 1e-4\n";
  for (const char *v : {"1", "-1"}) {
    Lmp l;
    const std::string msg = error_message(l, pair + "set atom 2 vx " + v + "\nrun 5 post no");
    const char *expect = v[0] == '-' ? "Fix ssph: atom 2 has a non-finite density inf at step 1"
                                     : "Fix ssph: atom 2 has a non-positive density 0 at step 1";
    EXPECT_NE(msg.find(expect), std::string::npos) << "message: " << msg;
  }
}

// The guard for each quantity it watches, each provoked alone (atom 2 made
// bad before "run 5"): a velocity of inf of an atom without neighbours moves
// it to inf in the first step's initial integration (position); the light
// and heavy pair of the test above with a heavy mass of 1e55 kg lets the light
// one's density fall to ~1e-154 (finite, positive: the continuity step's
// factor is 1/(1 - x + x^2 - x^3) at x ~ -1e52) in the first step, so its
// force stress K/rho^2 and the pair force overflow and the heavy atom's
// velocity turns infinite at that step's final integration (velocity); a density
// of 1e55 rho0 of Murnaghan's solid (n = 6) gives a finite phi^5 but an
// infinite p, caught at the setup's evaluation (pressure; its sound speed
// still finite); a NaN put into the deviatoric stress likewise (deviatoric
// stress).  Every message names the atom, the quantity and the step.  (The
// sound speed has its own guard, but no equation of state of the package
// gives a non-finite c with a finite p, so it cannot be provoked alone.)
TEST(Errors, GuardNamesEachQuantity)
{
  const double inf = std::numeric_limits<double>::infinity(), nan = std::numeric_limits<double>::quiet_NaN();
  struct Case {
    const char *message;
    const char *atoms;       // the lines after create_box
    const char *material;
    int field;               // 0: v of atom 2, 1: rho of atom 2, 2: S_xx of atom 2, -1: nothing
    double value;
  } cases[] = {
      {"atom 2 has a non-finite position inf at step 1",
       "create_atoms 1 single 0 0 0 units box\ncreate_atoms 1 single 0.5 0 0 units box\nmass * 0.1\n",
       "ice_elastic", 0, inf},
      {"atom 1 has a non-finite velocity inf at step 1",
       "create_atoms 1 single 0 0 0 units box\ncreate_atoms 2 single 0.1 0 0 units box\nmass 1 1e55\nmass 2 1\n"
       "set atom 2 vx 1\n", "ice_elastic", -1, 0.0},
      {"atom 2 has a non-finite pressure inf at step 0",
       "create_atoms 1 single 0 0 0 units box\ncreate_atoms 1 single 0.1 0 0 units box\nmass * 0.1\n",
       "ice_solid", 1, 917.0 * 1e55},
      {"atom 2 has a non-finite deviatoric stress nan at step 0",
       "create_atoms 1 single 0 0 0 units box\ncreate_atoms 1 single 0.1 0 0 units box\nmass * 0.1\n",
       "ice_elastic", 2, nan}};
  for (const auto &c : cases) {
    Lmp l;
    l.cmd(std::string("units si\nboundary f f f\natom_style atomic\natom_modify map array\n"
                      "region box block -1 1 -1 1 -1 1 units box\ncreate_box 2 box\n") + c.atoms +
          "pair_style ssph\npair_coeff * * " + MAT + " " + c.material + " " + c.material +
          " h 0.1\nneighbor 0.05 nsq\nfix state all ssph\ntimestep 1e-4\n");
    if (c.field >= 0) {
      l.cmd("run 0 post no");
      auto *fix = static_cast<LAMMPS_NS::FixSSPH *>(l.lmp->modify->get_fix_by_id("state"));
      const int i = l.lmp->atom->map(2);
      if (c.field == 0) l.lmp->atom->v[i][0] = c.value;
      if (c.field == 1) fix->rho[i] = c.value;
      if (c.field == 2) fix->S[i][0] = c.value;
    }
    const std::string msg = error_message(l, "run 5 post no");
    EXPECT_NE(msg.find(std::string("Fix ssph: ") + c.message), std::string::npos) << "message: " << msg;
  }
}

// A fixed step above the signal-time limit h / c_L of the pair (Courant factor
// 1) gets a WARNING with the factor, the atom and the step; below, none.  One
// particle of the elastic ice: c_L = 100 m/s, h = 0.1 m, limit 1e-3 s.
TEST(Warnings, TimeStepAboveTheCourantLimit)
{
  using ssph_test::warnings_of;
  const std::string scene = one_particle();
  auto w = warnings_of(scene + "timestep 0.004\nrun 3 post no");
  EXPECT_NE(w.find("Pair style ssph: the time step 0.004 exceeds the signal-time limit 0.001 of atom 1 at step 1 "
                   "(Courant factor 4)"), std::string::npos) << w;
  w = warnings_of(scene + "timestep 0.0009\nrun 3 post no");
  EXPECT_EQ(w.find("exceeds the signal-time limit"), std::string::npos) << w;
}

// A forgotten time step (units si's default 1e-8 s against the limit h/c_L =
// 1e-3 s of one elastic-ice particle: 1e-5 of it) gets one WARNING at the
// first step, naming the ratio and LAMMPS's default; 5e-7 s (5e-4) gets it
// without the default's hint; 2e-6 s (2e-3 of the limit), 1e-4 s (0.1) and a
// step chosen by fix ssph/adjust_dt get none.
TEST(Warnings, TimeStepFarBelowTheSignalTime)
{
  using ssph_test::warnings_of;
  const std::string scene = one_particle();
  auto w = warnings_of(scene + "run 3 post no\nrun 3 post no");
  EXPECT_NE(w.find("Pair style ssph: the time step 1e-08 (the default timestep of these units) is 1e-05 of the "
                   "signal-time limit 0.001 (Courant factor 1) at this step: 1000 steps advance 1e-05, 0.01 "
                   "signal times"), std::string::npos) << w;
  EXPECT_EQ(w.find("signal-time limit", w.find("signal-time limit") + 1), std::string::npos) << "once: " << w;
  w = warnings_of(scene + "timestep 5e-7\nrun 3 post no");
  EXPECT_NE(w.find("the time step 5e-07 is 0.0005"), std::string::npos) << w;    // (set, not the default)
  EXPECT_EQ(w.find("default timestep"), std::string::npos) << w;
  EXPECT_EQ(warnings_of(scene + "timestep 2e-6\nrun 3 post no"), "");    // 2e-3 of the limit: none
  EXPECT_EQ(warnings_of(scene + "timestep 1e-4\nrun 3 post no"), "");
  EXPECT_EQ(warnings_of(scene + "fix d all ssph/adjust_dt 0.3\nrun 3 post no"), "");
}

// Masses that do not fit the density get one WARNING per type at the set-up,
// naming the type, its material and the mean Shepard sum sum_j m_j/rho_j W_ij
// of its interior particles (1 with the particles' own volumes; a lattice's
// is 1 to within 1 %).  A cube of 8^3 sc sites (spacing 0.1, h = 0.13): the
// right mass 100 x 0.1^3 = 0.1 gets none; 1.2 (12 x) gets 12; atom_style
// sphere without a mass has LAMMPS's rmass pi/6 (diameter 1, density 1:
// 5.2 x) and the hint for per-atom masses; in a cube of two halves only the
// wrong half's type is named (its interior particles near the other half see
// its right volumes too: 3.79 rather than 4).  A periodic cube (its
// neighbours are ghosts: the volumes' forward and the sums' reverse
// communication) with 2 x the mass: 2, with newton on and off.  A 2d square
// lattice with the 3d mass rho0 dx^3 (the area per site is dx^2: 0.1 x) is
// too light.  No false alarm for right masses where the sums fall short of 1
// without an interior: a two-layer plate (h = 2 dx: 0.59 at every particle),
// a one-layer sheet, and a cube of two types mixed 80/20 (each type's own
// sum alone would give 0.2 for the minority).
TEST(Warnings, MassesThatDoNotFitTheDensity)
{
  using ssph_test::warnings_of;
  auto cube = [](const std::string &style, const std::string &masses, const std::string &split = "",
                 const char *boundary = "s s s", const char *newton = "on", const char *h = "0.13",
                 const char *z = "8") {
    return std::string("units si\nnewton ") + newton + "\nboundary " + boundary + "\natom_style " + style +
           "\natom_modify map array\nlattice sc 0.1\nregion box block 0 8 0 8 0 " + z +
           "\ncreate_box 2 box\ncreate_atoms 1 box\n" + split + masses + "pair_style ssph\npair_coeff * * " +
           MAT + " ice_elastic ice_elastic h " + h + "\nneighbor 0.04 nsq\nfix s all ssph\nrun 0 post no";
  };
  const std::string said = "Compute ssph/gradient (the gradient pass of fix ssph): the masses of type ";
  auto ratio = [&](const std::string &w, int type) {
    const std::string head = said + std::to_string(type) + " (material ice_elastic) do not fit its density: the "
                             "Shepard sum sum_j m_j/rho_j W_ij of its interior particles is ";
    const auto k = w.find(head);
    return k == std::string::npos ? -1.0 : std::stod(w.substr(k + head.size()));
  };
  EXPECT_EQ(warnings_of(cube("atomic", "mass * 0.1\n")), "");
  // the band [0.8, 1.25] of the mean: a mass 1.4 x too large is named, 1.2 x is not (nor 0.85 x)
  EXPECT_NEAR(ratio(warnings_of(cube("atomic", "mass * 0.14\n")), 1), 1.4, 0.014);
  EXPECT_EQ(warnings_of(cube("atomic", "mass * 0.12\n")), "");
  EXPECT_EQ(warnings_of(cube("atomic", "mass * 0.085\n")), "");
  EXPECT_NEAR(ratio(warnings_of(cube("atomic", "mass * 0.075\n")), 1), 0.75, 0.0075);
  auto w = warnings_of(cube("atomic", "mass * 1.2\n"));
  EXPECT_NEAR(ratio(w, 1), 12.0, 0.12) << w;
  EXPECT_EQ(w.find(said + "2"), std::string::npos) << w;
  w = warnings_of(cube("sphere", ""));
  EXPECT_NEAR(ratio(w, 1), 10.0 * M_PI / 6.0, 0.06) << w;
  EXPECT_NE(w.find("atom_style sphere: from diameter and density 1 unless set"), std::string::npos) << w;
  EXPECT_EQ(warnings_of(cube("sphere", "set type 1 mass 0.1\n")), "");
  const std::string halves = "region half block 0 8 0 8 0 4\nset region half type 2\n";
  w = warnings_of(cube("atomic", "mass 1 0.1\nmass 2 0.4\n", halves));
  EXPECT_GT(ratio(w, 2), 3.5) << w;
  EXPECT_LT(ratio(w, 2), 4.04) << w;
  EXPECT_EQ(w.find(said + "1"), std::string::npos) << w;
  for (const char *newton : {"on", "off"}) {
    w = warnings_of(cube("atomic", "mass * 0.2\n", "", "p p p", newton));
    EXPECT_NEAR(ratio(w, 1), 2.0, 0.02) << newton << ": " << w;
    EXPECT_EQ(warnings_of(cube("atomic", "mass * 0.1\n", "", "p p p", newton)), "") << newton;
  }
  // thin bodies and mixtures with the right masses
  EXPECT_EQ(warnings_of(cube("atomic", "mass * 0.1\n", "", "s s s", "on", "0.2", "1.5")), "");    // 2 layers
  EXPECT_EQ(warnings_of(cube("atomic", "mass * 0.1\n", "", "s s s", "on", "0.2", "0.5")), "");    // 1 layer
  EXPECT_EQ(warnings_of(cube("atomic", "mass * 0.1\n", "set type 1 type/fraction 2 0.2 4321\n")), "");
  // 2d: 16 x 16 sites of a square lattice, h = 0.13
  auto square = [](const char *mass) {
    return "units si\ndimension 2\nboundary s s p\natom_style atomic\natom_modify map array\nlattice sq 0.1\n"
           "region box block 0 16 0 16 -0.5 0.5\ncreate_box 1 box\ncreate_atoms 1 box\nmass 1 " +
           std::string(mass) + "\npair_style ssph\npair_coeff * * " + MAT +
           " ice_elastic h 0.13\nneighbor 0.02 bin\nfix s all ssph\nrun 0 post no";
  };
  w = warnings_of(square("0.1"));
  EXPECT_NEAR(ratio(w, 1), 0.1, 0.001) << w;
  EXPECT_NE(w.find("in 2d rho0 x area per particle, a mass per unit length in z"), std::string::npos) << w;
  EXPECT_EQ(warnings_of(square("1.0")), "");
}

// The scheme of a run is stated once at its set-up, with the defaults when
// they differ; a new pair_style states it again.
TEST(Warnings, SchemeStatedOnce)
{
  const std::string scene = std::string(box) + "pair_coeff * * " + MAT + " ice_elastic ice_elastic h 0.1\n"
                            "neighbor 0.02 nsq\nfix s all ssph\ntimestep 1e-4\n";
  auto said = ssph_test::log_of(std::string(box) + "pair_style ssph correction rates\n" + scene.substr(box.size()) +
                                    "run 1 post no\nrun 1 post no\npair_style ssph\npair_coeff * * " + MAT +
                                    " ice_elastic ice_elastic h 0.1\nrun 1 post no",
                                "SSPH scheme");
  EXPECT_EQ(said, "SSPH scheme: correction rates, viscosity switched, artificial stress off (defaults: correction "
                  "angular, viscosity switched, artificial stress off), plugin version " SSPH_VERSION "\n"
                  "SSPH scheme: correction angular, viscosity switched, artificial stress off (the defaults), "
                  "plugin version " SSPH_VERSION "\n");
  // a reduced sound speed is stated with the moduli it implies; one above 1 is refused
  said = ssph_test::log_of(std::string(box) + "pair_style ssph sound_speed 0.5\n" + scene.substr(box.size()) +
                               "run 1 post no",
                           "SSPH scheme");
  EXPECT_NE(said.find("artificial stress off, sound speed x 0.5 (elastic moduli x 0.25)"), std::string::npos) << said;
  Lmp l;
  EXPECT_NE(error_message(l, std::string(box) + "pair_style ssph sound_speed 1.5")
                .find("Pair style ssph sound_speed must be in (0, 1], got 1.5"),
            std::string::npos);
  // a porous state made at a reduced sound speed cannot be made stiffer again (its
  // stresses would leave the strengths); an elastic one can
  const std::string ice = SSPH_POTENTIALS "/ice.ssph";
  auto again = [&](const std::string &mat) {
    Lmp m;
    return error_message(m, std::string(box) + "pair_style ssph sound_speed 0.5\npair_coeff * * " + ice + " " +
                                mat + " " + mat + " h 0.1\nneighbor 0.02 nsq\nfix s all ssph\ntimestep 1e-4\n"
                                "run 1 post no\npair_style ssph sound_speed 0.7\nrun 1 post no");
  };
  EXPECT_NE(again("ice").find("Fix ssph: pair style ssph sound_speed 0.7 is above the 0.5 the state of the porous "
                              "material ice was made with"),
            std::string::npos)
      << again("ice");
  EXPECT_EQ(again("ice_elastic").find("ERROR"), std::string::npos) << again("ice_elastic");
}

// An atom that moves more than the neighbor skin in one step stops the run
// (the midpoint gradient pass would miss pairs): 10 m/s x 0.003 s = 0.03 m
// against a skin of 0.02 m; 0.001 s (0.01 m) runs.
TEST(Errors, MoveBeyondTheSkinInOneStep)
{
  const std::string scene = std::string(box) + "pair_style ssph\npair_coeff * * " + MAT +
                            " ice_elastic ice_elastic h 0.1\nneighbor 0.02 nsq\nfix s all ssph\nvelocity all set 10 0 0\n";
  {
    Lmp l;
    const std::string msg = error_message(l, scene + "timestep 0.003\nrun 3 post no");
    EXPECT_NE(msg.find("Fix ssph: atom 1 moved 0.03 in step 1, more than the neighbor skin 0.02"), std::string::npos)
        << "message: " << msg;
    // the remedy is the step, not the skin (a larger skin gets the same ERROR at a larger speed)
    EXPECT_NE(msg.find("the time step is too long for the atoms' speed; fix ssph/adjust_dt keeps it below the "
                       "Courant limit"),
              std::string::npos)
        << "message: " << msg;
  }
  Lmp l;
  EXPECT_EQ(error_message(l, scene + "timestep 0.001\nrun 3 post no"), "");
}

// A smoothing length too small for the lattice: a WARNING with the mean
// neighbour count.  A cube of 216 sites (spacing 0.1): h = 0.06 keeps the 6
// nearest sites within 2h (mean 5.0 with the faces); h = 0.13 many more.
TEST(Warnings, TooFewNeighbours)
{
  using ssph_test::warnings_of;
  auto scene = [](const char *h) {
    return "units si\nboundary s s s\natom_style atomic\nlattice sc 0.1\nregion box block 0 5 0 5 0 5\n"
           "create_box 1 box\ncreate_atoms 1 box\nmass 1 0.1\npair_style ssph\npair_coeff * * " + MAT +
           " ice_elastic h " + h + "\nneighbor 0.02 bin\nfix s all ssph\nrun 0 post no";
  };
  auto w = warnings_of(scene("0.06"));
  EXPECT_NE(w.find("Compute ssph/gradient (the gradient pass of fix ssph): the atoms have 5.0 neighbours within the kernel support 2h on average "
                   "(fewer than 20)"), std::string::npos) << w;
  w = warnings_of(scene("0.13"));
  EXPECT_EQ(w.find("neighbours within the kernel support"), std::string::npos) << w;
}

// Per-type masses not set: LAMMPS's own ERROR at the run (the pair reads
// rmass or mass); murnaghan_n = 1 (its EOS divides by n - 1).
TEST(Errors, MassesAndMurnaghanExponent)
{
  {
    Lmp l;
    const std::string msg = error_message(l, "units si\nboundary s s s\natom_style atomic\n"
                                          "region box block 0 1 0 1 0 1 units box\ncreate_box 1 box\n"
                                          "create_atoms 1 single 0.5 0.5 0.5 units box\npair_style ssph\n"
                                          "pair_coeff * * " + MAT + " ice_elastic h 0.1\nfix s all ssph\nrun 0");
    EXPECT_NE(msg.find("Not all per-type masses are set"), std::string::npos) << msg;
  }
  const std::string one = write_file("ssph_test_murnaghan.ssph",
      "# UNITS: si\nmaterial bad\n density 100\n eos murnaghan\n bulk_modulus 6e5\n murnaghan_n 1\nend\n");
  EXPECT_ERROR("pair_style ssph\npair_coeff * * " + one + " bad bad h 0.1", "murnaghan_n must differ from 1");
  std::remove(one.c_str());
}
// package omp 2 under an OpenMP runtime that gives one thread (OMP_THREAD_LIMIT=1,
// read at the start of the process: ctest runs this test so, as
// lammps.ThreadLimit): an ERROR at the set-up, not a run that sums half of the
// pairs.  Skipped unless the limit is set.
TEST(Errors, ThreadTeamSmallerThanAsked)
{
  const char *limit = std::getenv("OMP_THREAD_LIMIT");
  if (!limit || std::string(limit) != "1") GTEST_SKIP() << "needs OMP_THREAD_LIMIT=1";
  // (the instance is left undestroyed: LAMMPS's fix OMP of package omp 2 keeps
  // the per-thread data of the thread it never got uninitialised and crashes
  // in its destructor; the process ends with the test)
  Lmp &l = *new Lmp;
  const std::string msg = error_message(
      l, "package omp 2\nunits si\nboundary f f f\natom_style atomic\nregion box block -1 1 -1 1 -1 1 units box\n"
         "create_box 1 box\ncreate_atoms 1 single 0 0 0 units box\ncreate_atoms 1 single 0.1 0 0 units box\n"
         "mass * 0.1\npair_style ssph\npair_coeff * * " + MAT + " ice_elastic h 0.1\nfix state all ssph\n"
         "run 0 post no");
  EXPECT_NE(msg.find("Pair style ssph: 2 OpenMP threads were asked (package omp) but the OpenMP runtime gives 1"),
            std::string::npos) << "message: " << msg;
}

// The restart file names the plugin's version (fix ssph's global record starts with the mark -1 of
// the named layout and the version): a file of another version is read with a line that names
// both, and a record of another kind is refused with a message that names this version. The file
// is patched where the mark and the version stand.
TEST(Restart, FileNamesItsVersion)
{
  const std::string file = "ssph_test_version.restart." + std::to_string(getpid());
  const std::string scene = std::string(box) + "pair_style ssph\npair_coeff * * " + MAT +
                            " ice_elastic ice_elastic h 0.1\nneighbor 0.02 nsq\nfix s all ssph\ntimestep 1e-4\n";
  const std::string styles = "pair_style ssph\npair_coeff * * " + MAT + " ice_elastic ice_elastic h 0.1\n"
                             "neighbor 0.02 nsq\nfix s all ssph\n";
  {
    Lmp l;
    l.cmd(scene + "run 1 post no\nwrite_restart " + file);
  }
  std::string bytes;
  {
    std::ifstream in(file, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  auto as_bytes = [](double x) { return std::string(reinterpret_cast<const char *>(&x), sizeof x); };
  const auto mark = bytes.find(as_bytes(-1.0) + as_bytes(SSPH_VERSION_NUMBER) + "ledger heat ");
  ASSERT_NE(mark, std::string::npos) << "the mark, the version and the ledger are in the file";
  // the layout the record names: the arrays of an elastic scene, without the history of an EOS
  const auto layout = bytes.find("peratom ssph:rho 1 ssph:S 6 ssph:fsave 3", mark);
  EXPECT_NE(layout, std::string::npos);
  EXPECT_EQ(bytes.find("ssph:eos", mark), std::string::npos);
  EXPECT_NE(bytes.find("laws ice_elastic: eos linear\n", mark), std::string::npos);
  // the same version: read without a word
  EXPECT_EQ(ssph_test::log_of("read_restart " + file + "\n" + styles + "run 0 post no", "restart file was written by"), "");
  // a file of 1.2.3: read, and the log says so
  auto patched = [&](std::size_t where, double value) {
    std::string b = bytes;
    b.replace(where, 8, as_bytes(value));
    std::ofstream(file, std::ios::binary) << b;
  };
  patched(mark + 8, 10203);
  EXPECT_EQ(ssph_test::log_of("read_restart " + file + "\n" + styles + "run 0 post no", "restart file was written by"),
            "Fix ssph: the restart file was written by SSPH 1.2.3, read by SSPH " SSPH_VERSION "\n");
  // a record of another kind: refused, naming this version
  patched(mark, -2.0);
  Lmp l;
  const std::string msg = error_message(l, "read_restart " + file + "\n" + styles);
  EXPECT_NE(msg.find("is of another version of the plugin than SSPH " SSPH_VERSION), std::string::npos) << "[" << msg << "]";
  std::remove(file.c_str());
}

// The plugin refuses a LAMMPS other than the one it was compiled for (the version, the integer
// sizes of LAMMPS_SIZES), before any style exists; the check itself, without another LAMMPS:
TEST(Host, MismatchNamed)
{
  const ssph::LammpsBuild here{"4 Jul 2026", 4, 4, 8};
  EXPECT_EQ(ssph::host_mismatch(here, here), "");
  EXPECT_EQ(ssph::host_mismatch({"4 Feb 2025", 4, 4, 8}, here),
            "it was compiled for LAMMPS 4 Jul 2026, this is LAMMPS 4 Feb 2025");
  EXPECT_EQ(ssph::host_mismatch({"4 Jul 2026", 8, 8, 8}, here),
            "imageint has 32 bits in the plugin, 64 in this LAMMPS (LAMMPS_SIZES); tagint has 32 bits in "
            "the plugin, 64 in this LAMMPS (LAMMPS_SIZES)");
}

// compute ssph/atom's quantities are fix ssph's outputs, each declared once
// with its unit (FixSSPH::outputs, listed by the compute's ERROR): the table of doc/compute_ssph_atom.rst
// names each of them with that unit (si; "none" for dimensionless), and no
// other.  Rows "*a*, *b*" and "*a* ... *b*" name the columns of an array.
TEST(Outputs, DocTableIsTheFixs)
{
  // (the ERROR for an unknown quantity lists them all, each with its unit)
  Lmp l;
  const std::string msg = error_message(l, std::string(box) + "fix s all ssph\ncompute c all ssph/atom none");
  const auto known = msg.find("(known: ");
  ASSERT_NE(known, std::string::npos) << msg;
  std::map<std::string, std::string> unit;
  const std::string names_of = msg.substr(known + 8);
  for (std::size_t a = 0, b; (b = names_of.find(" [", a)) != std::string::npos; a = names_of.find(']', b) + 2) {
    const std::string u = names_of.substr(b + 2, names_of.find(']', b) - b - 2);
    unit[names_of.substr(a, b - a)] = u == "1" ? "none" : u;
  }
  EXPECT_GT(unit.size(), 40u);
  std::ifstream in(std::string(SSPH_DOC_DIR) + "/compute_ssph_atom.rst");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto table = text.find("   * - keyword");
  ASSERT_NE(table, std::string::npos);
  std::istringstream rows(text.substr(table, text.find("Restrictions", table) - table));
  std::string line;
  std::vector<std::string> names;
  std::map<std::string, std::string> documented;
  int column = 0;
  while (std::getline(rows, line)) {
    if (line.rfind("   * - ", 0) == 0) {
      names.clear();
      column = 0;
      const std::string cell = line.substr(7);
      for (std::size_t a = cell.find('*'); a != std::string::npos; a = cell.find('*', cell.find('*', a + 1) + 1))
        names.push_back(cell.substr(a + 1, cell.find('*', a + 1) - a - 1));
      if (names.size() == 2 && cell.find("...") != std::string::npos) {
        // *dsxx* ... *dsyz*: the six components
        const std::string stem = names[0].substr(0, names[0].size() - 2);
        names = {};
        for (const char *c : {"xx", "yy", "zz", "xy", "xz", "yz"}) names.push_back(stem + c);
      }
    } else if (line.rfind("     - ", 0) == 0 && ++column == 2) {
      for (const auto &n : names) documented[n] = line.substr(7);
    }
  }
  documented.erase("keyword");
  for (const auto &[name, u] : unit) {
    ASSERT_TRUE(documented.count(name)) << name << " is not in the doc's table";
    EXPECT_EQ(documented[name], u) << name;
  }
  for (const auto &[name, u] : documented) EXPECT_TRUE(unit.count(name)) << name << " is documented, not an output";
}
