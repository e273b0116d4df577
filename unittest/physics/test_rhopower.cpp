// SPDX-License-Identifier: GPL-2.0-only
// strength rhopower (physics/laws/rhopower.h): Y = Y_0 (rho/rho_0)^n, the
// yield stress of Sirono's (2004) agglomerate for an EOS that does not imply
// it.  The paper's ice on P-alpha (ice.ssph ice_palpha: Y_0 = 1549.2 Pa,
// n = 5.5) against the yield stress the paper's ice on Sirono's EOS (ice)
// implies, sqrt(2 T(rho) Sigma(rho)/3) with T = 6000 Pa phi^5, Sigma = 600 Pa
// phi^6: within 3e-5 from 100 to 300 kg/m^3 (bound 1e-4: Y_0 is given to five
// figures, sqrt(2 6000 600/3) = 1549.19...); and the keys' errors.
#include "physics/material.h"

#include "material_errors.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

using namespace ssph;

TEST(RhoPowerYield, IsTheAgglomeratesYieldStress)
{
  const Material palpha = ssph_test::material_of(ssph_test::material_block("ice.ssph", "ice_palpha", ""));
  const Material sirono = ssph_test::material_of(ssph_test::material_block("ice.ssph", "ice", ""));
  ASSERT_TRUE(palpha.strength && sirono.strength);
  double worst = 0.0;
  for (double rho = 100.0; rho <= 300.0; rho += 5.0) {
    const double phi = rho / 100.0, expect = std::sqrt(2.0 * 6000.0 * std::pow(phi, 5) * 600.0 * std::pow(phi, 6) / 3.0);
    EXPECT_NEAR(sirono.strength->yield_stress(rho, 0.0, 0.0), expect, 1e-9 * expect) << rho;
    worst = std::max(worst, std::fabs(palpha.strength->yield_stress(rho, 0.0, 0.0) / expect - 1.0));
  }
  std::printf("strength rhopower against Sirono's Y(rho): within %.3g\n", worst);
  EXPECT_LT(worst, 1e-4);
}

TEST(RhoPowerYield, KeyErrors)
{
  auto error = [](const std::string &change) {
    return ssph_test::material_error(ssph_test::material_block("ice.ssph", "ice_palpha", change));
  };
  EXPECT_EQ(error(""), "");
  std::string no_exponent = ssph_test::material_block("ice.ssph", "ice_palpha", "");
  no_exponent.replace(no_exponent.find("  rhopower_exponent     5.5\n"), 28, "");
  EXPECT_NE(ssph_test::material_error(no_exponent).find("rhopower_exponent"), std::string::npos)
      << ssph_test::material_error(no_exponent);
  EXPECT_NE(error("rhopower_yield -1").find("rhopower_yield"), std::string::npos) << error("rhopower_yield -1");
}
