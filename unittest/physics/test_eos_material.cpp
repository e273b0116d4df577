// SPDX-License-Identifier: GPL-2.0-only
#include "physics/laws/linear.h"
#include "physics/laws/murnaghan.h"
#include "physics/laws/sirono.h"
#include "physics/material.h"
#include "physics/power.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

using namespace ssph;

namespace {

const char *good = R"(# UNITS: si DATE: 2026-12-13
material elastic
  density       100.0
  eos           linear
  bulk_modulus  6.0e5
  shear_modulus 3.0e5
  av_alpha      1.0
  av_beta       2.0
end
material murn   # Murnaghan
  density 1000
  eos murnaghan
  bulk_modulus 2e9
  murnaghan_n 7
end
)";

std::string error_of(const std::string &text, const std::string &name)
{
  try {
    auto f = parse_material_file(text);
    make_material(f.materials.at(name));
  } catch (MaterialError &e) {
    return e.what();
  }
  return "";
}

}    // namespace

TEST(Material, ParseAndBuild)
{
  auto f = parse_material_file(good);
  EXPECT_EQ(f.units, "si");
  ASSERT_EQ(f.materials.size(), 2u);
  auto m = make_material(f.materials.at("elastic"));
  EXPECT_EQ(m.rho0, 100.0);
  EXPECT_EQ(m.mu, 3.0e5);
  EXPECT_EQ(m.av_alpha, 1.0);
  EXPECT_EQ(m.av_beta, 2.0);
  EXPECT_TRUE(m.has_strength());
  auto w = make_material(f.materials.at("murn"));
  EXPECT_FALSE(w.has_strength());
  EXPECT_EQ(w.av_alpha, 1.0);    // defaults
  EXPECT_EQ(w.av_beta, 0.0);
}

// p = K (rho/rho0 - 1): slope K/rho0, c = sqrt(K/rho0) (77.46 m/s for the paper's ice).
TEST(Eos, Linear)
{
  LinearEos eos(100.0, 6.0e5);
  double p, c;
  eos.evaluate(110.0, nullptr, p, c);
  EXPECT_NEAR(p, 6.0e4, 1e-9);
  EXPECT_NEAR(c, std::sqrt(6.0e3), 1e-12);
  eos.evaluate(100.0, nullptr, p, c);
  EXPECT_EQ(p, 0.0);
  eos.evaluate(90.0, nullptr, p, c);
  EXPECT_NEAR(p, -6.0e4, 1e-9);
}

// p = K0/n ((rho/rho0)^n - 1); c^2 = dp/drho, checked by a central difference.
TEST(Eos, Murnaghan)
{
  MurnaghanEos eos(1000.0, 2.0e9, 7.0);
  double p, c;
  eos.evaluate(1000.0, nullptr, p, c);
  EXPECT_EQ(p, 0.0);
  EXPECT_NEAR(c, std::sqrt(2.0e6), 1e-9);
  eos.evaluate(1100.0, nullptr, p, c);
  EXPECT_NEAR(p, 2.0e9 / 7.0 * (std::pow(1.1, 7) - 1.0), 1e-3);
  double pp, pm, cc;
  eos.evaluate(1100.0 + 1e-4, nullptr, pp, cc);
  eos.evaluate(1100.0 - 1e-4, nullptr, pm, cc);
  EXPECT_NEAR(c * c, (pp - pm) / 2e-4, 1e-6 * c * c);
}

TEST(Material, Errors)
{
  const std::string hdr = "# UNITS: si\n";
  EXPECT_NE(error_of(hdr + "material a\n eos linear\n bulk_modulus 1\nend\n", "a").find("missing 'density'"),
            std::string::npos);
  EXPECT_NE(error_of(hdr + "material a\n density -1\n eos linear\n bulk_modulus 1\nend\n", "a")
                .find("density must be > 0"),
            std::string::npos);
  EXPECT_NE(error_of(hdr + "material a\n density 1\n eos linear\n bulk_modulus -5\nend\n", "a")
                .find("bulk_modulus must be > 0"),
            std::string::npos);
  EXPECT_NE(error_of(hdr + "material a\n density 1\n eos linear\n bulk_modulus 1\n shear_modulus -2\nend\n", "a")
                .find("shear_modulus must be >= 0"),
            std::string::npos);
  EXPECT_NE(error_of(hdr + "material a\n density 1\n eos steam_table\n bulk_modulus 1\nend\n", "a")
                .find("unknown eos 'steam_table'"),
            std::string::npos);
  EXPECT_NE(error_of(hdr + "material a\n density 1\n eos linear\n bulk_modulus 1\n colour red\nend\n", "a")
                .find("unknown key 'colour'"),
            std::string::npos);
  EXPECT_NE(error_of(hdr + "material a\n density abc\n eos linear\n bulk_modulus 1\nend\n", "a")
                .find("'abc' is not a number"),
            std::string::npos);
  EXPECT_NE(error_of(hdr + "material a\n density 1\n eos murnaghan\n bulk_modulus 1\nend\n", "a")
                .find("missing 'murnaghan_n'"),
            std::string::npos);
  EXPECT_NE(error_of(hdr + "material a\n density 1\n", "a").find("has no 'end'"), std::string::npos);
  EXPECT_NE(error_of("material a\n density 1\n eos linear\n bulk_modulus 1\nend\n", "a").find("UNITS"),
            std::string::npos);
  EXPECT_NE(error_of(hdr + "material a\n density 1 2\nend\n", "a").find("line 3"), std::string::npos);
}

// The material exponents' powers by repeated squaring agree with std::pow to
// a few ulp (each squaring or product rounds once: at most 2 log2(e) + 1
// roundings, 11 for e = 32); other exponents are std::pow itself.
TEST(Power, WholeExponentsAgreeWithPowToAFewUlp)
{
  for (int e = 0; e <= 32; e++) {
    const ssph::Power pw(e);
    for (double x : {1e-3, 0.37, 0.999, 1.0, 1.0001, 1.7, 9.5, 1000.0}) {
      const double ref = std::pow(x, e);
      EXPECT_NEAR(pw(x), ref, 12.0 * std::numeric_limits<double>::epsilon() * ref) << "x = " << x << ", e = " << e;
    }
  }
  for (double e : {-1.0, 0.5, 4.25, 33.0})
    for (double x : {0.37, 1.7}) EXPECT_EQ(ssph::Power(e)(x), std::pow(x, e)) << "x = " << x << ", e = " << e;
}

// pair_style ssph sound_speed F builds the materials with stiffness F^2: every
// elastic modulus, pressure of an elastic state and elastic wave speed scales
// (by F^2, F^2 and F), the strengths and the compaction law do not (the
// Sirono ice of Schaefer et al. 2007: K0 = 6e5 Pa, Sigma0 = 600 Pa, T0 = 6000 Pa).
TEST(Material, StiffnessScalesTheElasticWavesOnly)
{
  const std::string text = std::string(good) + R"(
material ice
  density 100.0
  eos sirono
  bulk_modulus 6.0e5
  bulk_exponent 4.0
  compressive_strength 600.0
  compressive_exponent 6.0
  tensile_strength 6000.0
  tensile_exponent 5.0
  solid_density 1000.0
  shear_ratio 0.5
end
)";
  auto f = parse_material_file(text);
  const double F = 0.5, s = F * F;
  for (const char *name : {"elastic", "murn", "ice"}) {
    SCOPED_TRACE(name);
    const Material a = make_material(f.materials.at(name));
    const Material b = make_material(f.materials.at(name), s);
    // elastic states: 0.1 % compressed and stretched (inside the ice's elastic range,
    // Sigma/K0 = 1e-3 and T/K0 = 1e-2; its compacting branch starts at 0.1 %)
    for (double e : {1.0005, 0.999}) {
      const double rho = a.rho0 * e;
      double sa[8], sb[8], pa, ca, pb, cb;
      a.eos->init_state(sa);
      b.eos->init_state(sb);
      a.eos->evaluate(rho, sa, pa, ca);
      b.eos->evaluate(rho, sb, pb, cb);
      EXPECT_NEAR(pb, s * pa, 1e-12 * std::abs(pa));
      EXPECT_NEAR(cb, F * ca, 1e-12 * ca);
      EXPECT_NEAR(b.eos->signal_speed(rho, sb, cb), F * a.eos->signal_speed(rho, sa, ca),
                  1e-12 * ca);
      EXPECT_NEAR(b.eos->specific_energy(rho, sb), s * a.eos->specific_energy(rho, sa),
                  1e-12 * a.eos->specific_energy(rho, sa));
    }
    EXPECT_NEAR(b.shear_modulus(1.2 * a.rho0), s * a.shear_modulus(1.2 * a.rho0),
                1e-12 * a.shear_modulus(1.2 * a.rho0));
    EXPECT_EQ(b.yield_stress(1.2 * a.rho0, 0.0), a.yield_stress(1.2 * a.rho0, 0.0));
  }
  // the ice compacting (10 % above rho0: p_el far above Sigma): the pressure is the
  // strength Sigma(rho) of either; the unloading (signal) speed is the elastic one, x F
  const Material a = make_material(f.materials.at("ice")),
                 b = make_material(f.materials.at("ice"), s);
  double sa[8], sb[8], pa, ca, pb, cb;
  a.eos->init_state(sa);
  b.eos->init_state(sb);
  a.eos->evaluate(110.0, sa, pa, ca);
  b.eos->evaluate(110.0, sb, pb, cb);
  EXPECT_EQ(a.eos->process(sa), ssph::SironoEos::COMPACTION);
  EXPECT_EQ(b.eos->process(sb), ssph::SironoEos::COMPACTION);
  EXPECT_NEAR(pa, 600.0 * std::pow(1.1, 6), 1e-9);
  EXPECT_NEAR(pb, pa, 1e-9);
  EXPECT_NEAR(cb, ca, 1e-12 * ca);    // sqrt(a Sigma / rho): the strength's, not scaled
  // (at the softer ice's own reference density: rho0' = rho / (1 + Sigma/K) is 109.46
  // against 109.86 kg/m^3, so the ratio is F x 0.994)
  EXPECT_NEAR(b.eos->signal_speed(110.0, sb, cb) / a.eos->signal_speed(110.0, sa, ca), 0.994 * F,
              0.001);
}
