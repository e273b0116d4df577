// SPDX-License-Identifier: GPL-2.0-only
// fracture weibull in LAMMPS: two spheres of brittle ice (potentials/
// elastic.ssph ice_brittle) meet at 2 x 5 m/s and crack; the energy damage
// releases against the stored energy the state lost, the per-atom state
// against the model's bounds, and the outputs where no material has it.
#include "ssph_lammps.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

using ssph_test::Lmp;

namespace {

std::string brittle_pair(const char *correction)
{
  const double a = 0.15;
  return ssph_test::two_spheres(a, 0.5, 5.0, 0.0) + "pair_style ssph correction " + correction +
      " viscosity off\npair_coeff * * elastic.ssph ice_brittle ice_brittle h " + ssph_test::num(1.3 * a / std::sqrt(2.0)) +
      "\nneighbor 0.03 bin\nneigh_modify every 1 delay 0 check yes\nfix state all ssph\ntimestep 2e-4\n"
      "compute s all ssph/atom damage nactive nflaws wfracture\n"
      "compute sum all reduce sum c_s[4]\n"
      "variable fracture equal f_state[12]\nvariable rate equal f_state[5]\nvariable total equal f_state[10]\n"
      "variable wsum equal c_sum\nvariable kin equal ke\n"
      "thermo_style custom step ke v_total v_fracture v_wsum\nrun 0 post no\n";
}

}    // namespace

// Over 0.1 s the spheres meet, press and part; most particles crack.  The
// released energy (the fracture tally, element 12) is what the stored elastic
// energy lost beyond the stress power: the stress-rate tally, which holds the
// difference, stays below 1e-2 of the impact energy (measured 5.7e-4 off,
// 2.9e-3 angular; the Jaumann rate's own term reaches 1.7e-2 in the elastic
// pair while it presses, 1.4e-3 after), while the fracture tally is 0.50 and
// 0.28 of it.  Planted: the shear share released twice puts the stress-rate
// tally at 0.50 of the impact energy.  The tally is the
// sum of the per-atom wfracture (1e-12); D lies in [0, n_a/n]; each particle
// has at least one flaw and the mean count is ln N + O(1/N) (N = 1246 atoms
// of the material: 7.13, within 4 sigma = 4 sqrt(ln N/N) = 0.30).
TEST(Fracture, ReleasedEnergyIsTheStoredEnergyLost)
{
  for (const char *mode : {"off", "angular"}) {
    Lmp l;
    l.cmd(brittle_pair(mode));
    const double k0 = l.variable("kin");
    l.cmd("run 500 post no");
    const double fracture = l.variable("fracture") / k0, rate = l.variable("rate") / k0;
    std::printf("correction %s: fracture %.4f, stress-rate %.2e, total %.2e of the impact energy\n", mode,
                fracture, rate, l.variable("total") / k0 - 1.0);
    EXPECT_GT(fracture, 0.2);
    EXPECT_LT(std::fabs(rate), 1e-2);
    EXPECT_NEAR(l.variable("wsum") / k0, fracture, 1e-12);
    const auto s = l.gather("c_s", 4);
    const std::size_t n = s.size() / 4;
    double mean_flaws = 0.0, cracked = 0.0;
    for (std::size_t i = 0; i < n; i++) {
      const double D = s[4 * i], na = s[4 * i + 1], nf = s[4 * i + 2];
      EXPECT_GE(D, 0.0);
      EXPECT_LE(D, na / nf * (1.0 + 1e-12));
      EXPECT_GE(nf, 1.0);
      mean_flaws += nf / n;
      cracked += D > 0.0 ? 1.0 / n : 0.0;
    }
    EXPECT_GT(cracked, 0.5);
    EXPECT_NEAR(mean_flaws, std::log(static_cast<double>(n)), 4.0 * std::sqrt(std::log(n) / n));
  }
}

// Where no material has fracture, compute ssph/atom refuses its outputs with
// a clear ERROR, and a scene's cost is not raised by it: fix ssph keeps no
// damage arrays (its per-atom memory is that of the scene without the law).
TEST(Fracture, OutputsNeedAMaterialWithIt)
{
  Lmp l;
  l.cmd(ssph_test::two_spheres(0.15, 0.5, 5.0, 0.0) +
        "pair_style ssph\npair_coeff * * elastic.ssph ice_elastic ice_elastic h 0.14\nfix state all ssph\n");
  const auto msg = ssph_test::error_message(l, "compute s all ssph/atom damage\nrun 0 post no");
  EXPECT_NE(msg.find("damage"), std::string::npos) << msg;
  EXPECT_NE(msg.find("fracture weibull"), std::string::npos) << msg;
}

// Flaws come from atom IDs: a scene without them stops with an ERROR.
TEST(Fracture, NeedsAtomIDs)
{
  Lmp l;
  l.cmd("units si\natom_style atomic\natom_modify id no\nlattice fcc 0.15\nregion b block -1 1 -1 1 -1 1 units box\n"
        "create_box 1 b\ncreate_atoms 1 region b\nmass 1 0.084375\n"
        "pair_style ssph\npair_coeff * * elastic.ssph ice_brittle h 0.14\nfix state all ssph\n");
  const auto msg = ssph_test::error_message(l, "run 0 post no");
  EXPECT_NE(msg.find("the atoms need IDs"), std::string::npos) << msg;
}
