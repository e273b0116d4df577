// SPDX-License-Identifier: GPL-2.0-only
// In-process LAMMPS tests of the porous agglomerate: Sirono EOS, von Mises.
#include "ssph_lammps.h"

#include "physics/palpha.h"

#include "fix_ssph.h"
#include "modify.h"
#include "update.h"

#include <gtest/gtest.h>

#include <fstream>

#include <cmath>
#include <cstdio>
#include <string>
#include <utility>

using ssph_test::error_message;
using ssph_test::Lmp;

namespace {

const std::string ICE = SSPH_POTENTIALS "/ice.ssph";


// A block of porous matter between a fixed and a moving piston, periodic
// laterally (examples/porous_compression and dust_compression, reduced: 11
// layers of 0.05 m): `coeff` the material file and the materials of block and
// pistons, of density `density`; the block's mean rho, p, rho0' and largest
// branch and its geometric density M/V (rhogeo) as variables.
struct Piston {
  std::string coeff;
  double density;
  std::string pair;    // the pair_style line's arguments
  double vp, dt;       // piston speed [m/s], time step [s]
};

std::string piston_block(const Piston &c)
{
  char buf[4096];
  std::snprintf(buf, sizeof(buf),
                "units si\nboundary f p p\natom_style atomic\natom_modify map array\n"
                "variable dx equal 0.05\nvariable L0 equal 11*v_dx\n"
                "lattice sc 0.05\n"
                "region box block $(-4.5*v_dx) $(v_L0+8.5*v_dx) $(-0.5*v_dx) $(3.5*v_dx) $(-0.5*v_dx) $(3.5*v_dx) units box\n"
                "create_box 2 box\n"
                "region blk block $(-0.1*v_dx) $(10.1*v_dx) INF INF INF INF units box\n"
                "region pl block $(-3.1*v_dx) $(-0.9*v_dx) INF INF INF INF units box\n"
                "region pr block $(10.9*v_dx) $(13.1*v_dx) INF INF INF INF units box\n"
                "create_atoms 1 region blk\ncreate_atoms 2 region pl\ncreate_atoms 2 region pr\n"
                "mass * $(%.17g*v_dx^3)\ngroup block type 1\ngroup right region pr\n"
                "pair_style %s\npair_coeff * * %s h 0.065\n"
                "neighbor 0.015 bin\nneigh_modify every 1 delay 0 check yes\n"
                "fix state block ssph\nfix yield block ssph/vonmises\ntimestep %.17g\n"
                "fix push right move linear -%g 0 0 units box\n"
                "compute s block ssph/atom rho pressure rho0p branch\n"
                "compute rho block reduce ave c_s[1]\ncompute p block reduce ave c_s[2]\n"
                "compute rho0p block reduce ave c_s[3]\ncompute bmax block reduce max c_s[4]\n"
                "variable xr0 equal $(xcm(right,x))\n"
                "variable rhogeo equal %.17g*v_L0/(v_L0-(v_xr0-xcm(right,x)))\n"
                "variable rho equal c_rho\nvariable p equal c_p\nvariable rho0p equal c_rho0p\n"
                "variable bmax equal c_bmax\n"
                "thermo_style custom step c_rho v_rhogeo c_p c_rho0p c_bmax\n",
                c.density, c.pair.c_str(), c.coeff.c_str(), c.dt, c.vp, c.density);
  return buf;
}

// The paper's ice (Sigma = 600 Pa phi^6 as variable sig), pushed at vp
std::string block(double vp, const std::string &coeff = ICE + " ice ice_plastic")
{
  return piston_block({coeff, 100.0, "ssph", vp, 1.0e-4}) +
         "variable sig equal 600.0*(c_rho/100.0)^6\n"
         "thermo_style custom step c_rho v_rhogeo c_p v_sig c_rho0p c_bmax\n";
}

// The block's styles again after read_restart of `file` (the porous materials)
std::string block_after_restart(const std::string &file)
{
  return "read_restart " + file + "\npair_style ssph\npair_coeff * * " + ICE + " ice ice_plastic h 0.065\n"
         "neighbor 0.015 bin\nneigh_modify every 1 delay 0 check yes\n"
         "fix state block ssph\nfix yield block ssph/vonmises\n";
}

}    // namespace

// Quasi-static uniaxial compression (piston 0.2 m/s; compaction waves run at
// sqrt(dSigma/drho) = 6 m/s and faster) to 80 % of the length: the block's mean
// pressure follows Sigma(mean rho) (measured within 1 %, bound 5 %: the
// dynamic overpressure of the compaction front), the continuity density
// follows the geometric M/V (measured 0.4 %, bound 1 %).  Unloading (piston
// withdrawn until p = 0, then held) is elastic: every particle ends on the
// elastic branch near zero pressure (bound 10 % of Sigma at the maximum: the
// block rings after the stop) with a permanently raised density rho ~ rho0'
// ~ 1.25 rho0.
TEST(Porous, UniaxialCompressionTracesSigma)
{
  Lmp l;
  l.cmd(block(0.2));
  double worst_p = 0.0, worst_rho = 0.0;
  int nsample = 0;
  for (int k = 0; k < 11; k++) {
    l.cmd("run 500 post no");
    const double rho = l.variable("rho"), p = l.variable("p"), sig = l.variable("sig"), geo = l.variable("rhogeo");
    worst_rho = std::max(worst_rho, std::fabs(rho / geo - 1.0));
    if (rho > 101.0) {
      worst_p = std::max(worst_p, std::fabs(p / sig - 1.0));
      nsample++;
    }
  }
  const double rho_max = l.variable("rho");
  std::printf("compression to rho = %.2f: max |p/Sigma - 1| = %.3f over %d samples, "
              "max |rho/rho_geo - 1| = %.4f\n", rho_max, worst_p, nsample, worst_rho);
  EXPECT_GT(rho_max, 120.0);
  EXPECT_GE(nsample, 8);
  EXPECT_LT(worst_p, 0.05);
  EXPECT_LT(worst_rho, 0.01);
  EXPECT_LE(l.variable("bmax"), 1.0) << "no tensile yield while compressing";

  // unload: withdraw the piston slowly until the mean pressure reaches zero
  // (the elastic recovery L Sigma/K(rho0') is below 1 mm), then hold it there
  l.cmd("unfix push\nfix pull right move linear 0.01 0 0 units box\n"
        "fix stop all halt 10 v_p < 0.0 error continue\nrun 5000 post no\n"
        "unfix stop\nunfix pull\nrun 500 post no");
  const double rho = l.variable("rho"), p = l.variable("p"), rho0p = l.variable("rho0p");
  const double sig_max = 600.0 * std::pow(rho_max / 100.0, 6);
  std::printf("unloaded: rho %.3f, rho0' %.3f, p %.1f Pa (Sigma at the maximum %.0f Pa)\n", rho,
              rho0p, p, sig_max);
  EXPECT_EQ(l.variable("bmax"), 0.0) << "every particle elastic after unloading";
  EXPECT_LT(std::fabs(p), 0.1 * sig_max);
  EXPECT_NEAR(rho / rho0p, 1.0, 0.005);
  EXPECT_GT(rho, 1.18 * 100.0);
  EXPECT_NEAR(rho0p / rho_max, 1.0, 0.01);
}

// Pure shear v = (e x, -e y, 0), prescribed (fix move): the stress grows as
// Hooke's law, S_xx = 2 mu e t, then yields at Y = sqrt(2 T Sigma/3) = 1549 Pa.
// Radial return leaves sqrt(3 J2) = Y exactly; the paper's (Benz) form
// leaves it at or below Y.  The yield bounds are round-off (1e-12, 1e-9): the
// corrected gradient of the linear field is exact.  Hooke's law holds to
// 1e-5: fix move advances x by explicit Euler, so the chord velocities of a
// step see the gradient e/(1 + e dt/2) (measured 1.6e-6).
TEST(Porous, PureShearYieldsAtY)
{
  for (const char *form : {"radial", "benz"}) {
    Lmp l;
    char buf[2048];
    std::snprintf(buf, sizeof(buf),
                  "units si\nboundary s s p\natom_style atomic\natom_modify map array\n"
                  "lattice sc 0.05\nregion box block 0 8 0 8 0 3 units lattice\ncreate_box 1 box\n"
                  "create_atoms 1 box\nmass 1 0.0125\n"
                  "pair_style ssph\npair_coeff * * %s ice h 0.065\n"
                  "group none empty\nfix state none ssph\nfix yield all ssph/vonmises form %s\n"
                  "variable vx atom 1.0*(x-0.175)\nvariable vy atom -1.0*(y-0.175)\n"
                  "velocity all set v_vx v_vy 0.0\n"
                  "fix shear all move variable NULL NULL NULL v_vx v_vy NULL\n"
                  "timestep 1.0e-5\n"
                  "compute s all ssph/atom sxx vonmises yield vmfactor wplastic rho\n",
                  ICE.c_str(), form);
    l.cmd(buf);
    l.cmd("run 50 post no");    // t = 5e-4 s < t_yield = 1.49e-3 s
    const double t1 = 50 * 1e-5;
    auto s = l.gather("c_s", 6);
    auto x = l.gather("x", 3);
    const std::size_t n = x.size() / 3;
    double err_hooke = 0.0;
    for (std::size_t i = 0; i < n; i++) {
      const bool interior = x[3 * i] > 0.12 && x[3 * i] < 0.23 && x[3 * i + 1] > 0.12 && x[3 * i + 1] < 0.23;
      if (interior) err_hooke = std::max(err_hooke, std::fabs(s[6 * i] / (2 * 3.0e5 * t1) - 1.0));
    }
    l.cmd("run 250 post no");    // t = 3e-3 s: yielded
    s = l.gather("c_s", 6);
    x = l.gather("x", 3);
    double over = 0.0, under_interior = 0.0;
    int nyield = 0;
    for (std::size_t i = 0; i < n; i++) {
      const double vm = s[6 * i + 1], Y = s[6 * i + 2];
      over = std::max(over, vm / Y - 1.0);
      const bool interior = x[3 * i] > 0.12 && x[3 * i] < 0.23 && x[3 * i + 1] > 0.12 && x[3 * i + 1] < 0.23;
      if (interior) {
        under_interior = std::max(under_interior, 1.0 - vm / Y);
        if (s[6 * i + 3] < 1.0) nyield++;
        EXPECT_GT(s[6 * i + 4], 0.0) << "plastic work";
        // steady flow from t_y = Y/(sqrt(3) 2 mu eps_dot) = 1.4907e-3 s on: the plastic work is the
        // stress power 2 Y eps_dot/sqrt(3) per volume (measured to 1e-4; the yield onset falls
        // inside a step of 1e-5 s: bound 1 %)
        if (std::string(form) == "radial") {
          const double Y0 = 1549.1933, ty = Y0 / (std::sqrt(3.0) * 2.0 * 3.0e5);
          const double expect = 2.0 * Y0 / std::sqrt(3.0) * (3.0e-3 - ty) * 0.0125 / 100.0;
          EXPECT_NEAR(s[6 * i + 4] / expect, 1.0, 0.01);
        }
      }
    }
    std::printf("pure shear (%s): Hooke error %.2g, max sqrt(3J2)/Y - 1 = %.2g, interior max "
                "1 - sqrt(3J2)/Y = %.2g, %d interior atoms yielding\n",
                form, err_hooke, over, under_interior, nyield);
    EXPECT_LT(err_hooke, 1e-5);
    EXPECT_LE(over, 1e-12);
    EXPECT_GT(nyield, 0);
    // the fix's global scalar is the plastic work of its group: the sum of the per-atom tallies
    double wsum = 0.0;
    for (std::size_t i = 0; i < n; i++) wsum += s[6 * i + 4];
    l.cmd("variable wp equal f_yield");
    EXPECT_GT(wsum, 0.0);
    EXPECT_NEAR(l.variable("wp"), wsum, 1e-12 * wsum);
    if (std::string(form) == "radial") EXPECT_LT(under_interior, 1e-9);
  }
}

// The paper's ice sphere at rest, with velocity noise of 1 mm/s, over ten
// sound-crossing times (2R/c_L = 0.01 s): no spurious compaction (every
// particle elastic, rho0' unchanged), pressure far below Sigma0 = 600 Pa,
// no growth of the kinetic energy.
TEST(Porous, IceSphereAtRestStaysAtRest)
{
  Lmp l;
  char buf[2048];
  std::snprintf(buf, sizeof(buf),
                "units si\nboundary s s s\natom_style atomic\natom_modify map array\n"
                "lattice fcc 0.1134\nregion box block -1 1 -1 1 -1 1 units box\ncreate_box 1 box\n"
                "region ball sphere 0 0 0 0.5 units box\ncreate_atoms 1 region ball\n"
                "mass 1 $(100.0*0.1134^3/4.0)\n"
                "pair_style ssph\npair_coeff * * %s ice h $(1.3*0.1134/sqrt(2.0))\n"
                "neighbor 0.02 bin\nneigh_modify every 1 delay 0 check yes\n"
                "fix state all ssph\nfix yield all ssph/vonmises\nfix dt all ssph/adjust_dt 0.3\n"
                "variable nx atom normal(0.0,1.0e-3,11)\nvariable ny atom normal(0.0,1.0e-3,12)\n"
                "variable nz atom normal(0.0,1.0e-3,13)\nvelocity all set v_nx v_ny v_nz\n"
                "compute s all ssph/atom pressure rho0p branch vonmises\n"
                "compute pmax all reduce max c_s[1]\ncompute pmin all reduce min c_s[1]\n"
                "compute r0max all reduce max c_s[2]\ncompute r0min all reduce min c_s[2]\n"
                "compute bmax all reduce max c_s[3]\ncompute smax all reduce max c_s[4]\n"
                "variable pmax equal c_pmax\nvariable pmin equal c_pmin\nvariable r0max equal c_r0max\n"
                "variable r0min equal c_r0min\nvariable bmax equal c_bmax\nvariable smax equal c_smax\n"
                "variable ke equal ke\nthermo_style custom step time ke c_pmax c_bmax\nrun 0 post no\n",
                ICE.c_str());
  l.cmd(buf);
  const double ke0 = l.variable("ke");
  double pabs = 0.0, smax = 0.0, kemax = 0.0, bmax = 0.0;
  while (l.time() < 0.1) {
    l.cmd("run 50 post no");
    pabs = std::max(pabs, std::max(l.variable("pmax"), -l.variable("pmin")));
    smax = std::max(smax, l.variable("smax"));
    kemax = std::max(kemax, l.variable("ke"));
    bmax = std::max(bmax, l.variable("bmax"));
  }
  std::printf("ice sphere at rest: max |p| %.3g Pa, max sqrt(3J2) %.3g Pa, max KE/KE0 %.3f, "
              "rho0' in [%.17g, %.17g]\n", pabs, smax, kemax / ke0, l.variable("r0min"), l.variable("r0max"));
  EXPECT_EQ(bmax, 0.0);
  EXPECT_EQ(l.variable("r0min"), 100.0);
  EXPECT_EQ(l.variable("r0max"), 100.0);
  EXPECT_LT(pabs, 60.0);
  EXPECT_LT(smax, 60.0);
  EXPECT_LT(kemax, 1.1 * ke0);
}

// A restart keeps the porous history (rho0') and the plastic work.
TEST(Porous, RestartKeepsHistory)
{
  const std::string file = "ssph_test_porous.restart";
  std::vector<double> ref;
  {
    Lmp l;
    l.cmd(block(0.2) + "compute h block ssph/atom rho0p wplastic rho\nrun 1500 post no");
    ref = l.gather("c_h", 3);
  }
  {
    Lmp l;
    l.cmd(block(0.2) + "run 750 post no\nwrite_restart " + file);
  }
  Lmp l;
  l.cmd(block_after_restart(file) + "fix push right move linear -0.2 0 0 units box\n"
        "compute h block ssph/atom rho0p wplastic rho\nrun 750 post no");
  const auto h = l.gather("c_h", 3);
  double d = 0.0, wmax = 0.0, r0 = 0.0;
  for (std::size_t i = 0; i < h.size(); i++) {
    if (ref[i] != 0.0) d = std::max(d, std::fabs(h[i] / ref[i] - 1.0));
    if (i % 3 == 1) wmax = std::max(wmax, ref[i]);
    if (i % 3 == 0) r0 = std::max(r0, ref[i]);
  }
  std::printf("porous restart: max rel. difference %.3g (rho0' up to %.2f, plastic work up to %.3g J)\n",
              d, r0, wmax);
  EXPECT_GT(r0, 101.0);
  EXPECT_GT(wmax, 0.0);
  EXPECT_LT(d, 1e-10);
  std::remove(file.c_str());
}

TEST(Porous, Errors)
{
  const char *box = "units si\nboundary s s s\natom_style atomic\n"
                    "region box block 0 1 0 1 0 1 units box\ncreate_box 1 box\n"
                    "create_atoms 1 single 0.5 0.5 0.5 units box\nmass * 1.0\n";
  {
    Lmp l;
    EXPECT_NE(error_message(l, std::string(box) + "fix y all ssph/vonmises form tresca")
                  .find("Unknown fix ssph/vonmises form tresca"), std::string::npos);
  }
  {
    Lmp l;
    EXPECT_NE(error_message(l, std::string(box) + "fix y all ssph/vonmises limit 2")
                  .find("Unknown fix ssph/vonmises keyword limit"), std::string::npos);
  }
  {
    Lmp l;
    const std::string msg = error_message(l, std::string(box) + "pair_style ssph\npair_coeff * * " + ICE +
                                                 " ice h 0.1\nfix s all ssph\n"
                                                 "compute c all ssph/atom vmfactor\nrun 0");
    EXPECT_NE(msg.find("Compute ssph/atom vmfactor needs the stress model vonmises: von Mises plasticity (fix ssph/vonmises)"), std::string::npos) << msg;
  }
  {
    Lmp l;
    std::FILE *fp = std::fopen("ssph_test_bad_sirono.ssph", "w");
    std::fputs("# UNITS: si\nmaterial ice\n density 100\n eos sirono\n bulk_modulus 6e5\n"
               " bulk_exponent 4\n compressive_strength 600\n compressive_exponent 6\n"
               " tensile_exponent 5\n solid_density 1000\n shear_ratio 0.5\nend\n", fp);
    std::fclose(fp);
    const std::string msg = error_message(l, std::string(box) + "pair_style ssph\n"
                                                 "pair_coeff * * ssph_test_bad_sirono.ssph ice h 0.1");
    EXPECT_NE(msg.find("missing 'tensile_strength'"), std::string::npos) << msg;
    std::remove("ssph_test_bad_sirono.ssph");
  }
}

// The time step of compacting particles uses the unloading (elastic) speed:
// compute ssph/atom cl of every compacting particle of the compressed block is
// sqrt(K(rho0')/rho0' + 4 mu/(3 rho)) with mu = K(rho)/2 (relative 1e-12),
// not the slower sqrt(dSigma/drho + 4 mu/(3 rho)) of the EOS's c.
TEST(Porous, CompactingParticlesStepWithTheElasticSpeed)
{
  Lmp l;
  l.cmd(block(0.4) + "compute c block ssph/atom rho rho0p branch cl cs\nrun 400 post no");
  const auto v = l.gather("c_c", 5);
  int compacting = 0;
  double err = 0.0;
  auto K = [](double y) { return 6.0e5 * std::pow(y / 100.0, 4.0); };
  for (std::size_t i = 0; i < v.size(); i += 5) {
    if (v[i] == 0.0 || v[i + 2] != 1.0) continue;    // the pistons (no state) and elastic particles
    compacting++;
    const double rho = v[i], x = v[i + 1];
    const double expect = std::sqrt(K(x) / x + 4.0 * 0.5 * K(rho) / (3.0 * rho));
    err = std::max(err, std::fabs(v[i + 3] / expect - 1.0));
    EXPECT_LT(v[i + 4], 0.5 * std::sqrt(K(x) / x));    // the EOS's c is the slow compaction speed
  }
  std::printf("compacting particles: %d, cl against the elastic speed: %.3g\n", compacting, err);
  EXPECT_GT(compacting, 10);
  EXPECT_LT(err, 1e-12);
}

// The energy budget of a porous collision closes with the EOS's irreversible
// work: two 0.5 m spheres of the paper's ice, head-on at 2 x 10 m/s, quick
// lattice, 600 steps (0.14 s, the bodies have come to rest).  kinetic +
// bulk + shear elastic + deviatoric plastic work + viscous heat + compaction
// + tensile-yield work - stress-rate work (fix ssph's total) stays at its start
// to 0.08 % (measured, with the switched viscosity and the adaptive step) with
// the energy-consistent corrections (off, consistent, angular); bound 1 % (the
// issue's target); without the stress-rate work -0.13 / -0.11 / -0.11 %, the
// same bound (the tally hides no error here).  The
// compaction work is about 30 % of the impact energy (without its tally the
// budget would miss that), so the bound separates.  The paper's rates
// gains about 30 % (its strain rate does work the forces do not: the energy
// error of doc/schemes.md, "What each mode conserves"), recorded as > 5 %.
TEST(Porous, EnergyBudgetCloses)
{
  const char *modes[4] = {"off", "consistent", "angular", "rates"};
  for (const char *mode : modes) {
    Lmp l;
    const double a = 0.2235, R = 0.5, g = 0.5 * a / std::sqrt(2.0);
    char buf[4096];
    std::snprintf(buf, sizeof(buf),
                  "units si\nboundary s s s\natom_style atomic\natom_modify map array\nlattice fcc %g\n"
                  "region box block -3 3 -2 2 -2 2 units box\ncreate_box 2 box\n"
                  "region s1 sphere %.17g 0 0 %g units box\nregion s2 sphere %.17g 0 0 %g units box\n"
                  "create_atoms 1 region s1\ncreate_atoms 2 region s2\nmass * %.17g\n"
                  "group left type 1\ngroup right type 2\n"
                  "velocity left set 10 0 0 units box\nvelocity right set -10 0 0 units box\n"
                  "pair_style ssph correction %s\npair_coeff * * %s ice ice h %.17g\n"
                  "neighbor %g bin\nneigh_modify every 1 delay 0 check yes\n"
                  "fix state all ssph\nfix yield all ssph/vonmises\nfix dt all ssph/adjust_dt 0.3\n"
                  "compute s all ssph/atom ebulk eshear wcompact wtensile\n"
                  "compute sum all reduce sum c_s[1] c_s[2] c_s[3] c_s[4]\n"
                  "variable etot equal ke+c_sum[1]+c_sum[2]+f_yield+f_state[1]+f_state[3]+f_state[4]-f_state[2]-f_state[5]\n"
                  "variable wc equal f_state[3]\nvariable wcsum equal c_sum[3]\nvariable wt equal f_state[4]\n"
                  // the fix's own terms and total: the same sums, formed by the fix
                  "variable dke equal f_state[6]-ke\nvariable del equal f_state[7]+f_state[8]-c_sum[1]-c_sum[2]\n"
                  "variable dpl equal f_state[9]-f_yield\nvariable dtot equal f_state[10]-v_etot\nvariable wsr equal f_state[5]\n"
                  "thermo_style custom step ke v_etot v_wc v_wcsum v_wt\nrun 0 post no\n",
                  a, -R - g, R, R + g, R, 100.0 * a * a * a / 4.0, mode, ICE.c_str(), 1.3 * a / std::sqrt(2.0), 0.2 * a);
    l.cmd(buf);
    const double e0 = l.variable("etot");
    l.cmd("run 600 post no");
    const double e1 = l.variable("etot"), wc = l.variable("wc");
    std::printf("porous head-on, correction %-10s: budget %+.4f, compaction work %.3f, tensile %.3g, "
                "stress-rate work %+.3g of the impact energy\n",
                mode, e1 / e0 - 1.0, wc / e0, l.variable("wt") / e0, l.variable("wsr") / e0);
    EXPECT_NEAR(l.variable("wcsum"), wc, 1e-9 * wc);    // per atom and global tallies agree
    // fix ssph's vector against the same sums the long way (round-off of sums over ~2000 atoms)
    for (const char *d : {"dke", "del", "dpl", "dtot"}) EXPECT_LT(std::fabs(l.variable(d)), 1e-12 * e0) << d;
    EXPECT_GT(wc, 0.2 * e0);
    EXPECT_GE(l.variable("wt"), 0.0);
    // and without the stress-rate work (a tally that could hide an error of
    // the model): its own share is small here, so the budget closes without it too
    const double e1_without = e1 + l.variable("wsr");
    std::printf("  without the stress-rate work: budget %+.4f\n", e1_without / e0 - 1.0);
    if (std::string(mode) == "rates") EXPECT_GT(e1 / e0 - 1.0, 0.05);
    else EXPECT_LT(std::fabs(e1 / e0 - 1.0), 0.01);
    if (std::string(mode) != "rates") EXPECT_LT(std::fabs(e1_without / e0 - 1.0), 0.01);
  }
}

// The porous history (rho0', branch, compaction and tensile work: 4 values)
// leaves the restart and exchange records of a scene without a porous EOS;
// neither scene has fracture or an EOS of the internal energy, whose state
// and work (9 values) and e with its heat owed and kept (3) the largest record holds.
// Such a restart read into a porous scene starts every atom at the material's
// initial history rho0' = rho0 = 100: after the setup's evaluation the atoms
// on the elastic branch keep exactly 100, those the elastic run compressed
// beyond Sigma have compacted to 100 < rho0' < rho; the compression then runs
// (without the start rho0' would be 0 and the setup non-finite: the guard
// stops it).
TEST(Porous, HistoryTravelsOnlyWithAPorousEos)
{
  const std::string file = "ssph_test_history.restart";
  const std::string elastic = SSPH_POTENTIALS "/elastic.ssph";
  auto record = [](Lmp &l) {
    auto *fix = static_cast<LAMMPS_NS::FixSSPH *>(l.lmp->modify->get_fix_by_id("state"));    // dlopen-ed: no type info here
    return std::make_pair(fix->size_restart(0), fix->maxsize_restart());
  };
  {
    Lmp l;
    l.cmd(block(0.2) + "run 0 post no");
    const auto [size, max] = record(l);
    EXPECT_EQ(size, max - 12);
  }
  {
    Lmp l;
    l.cmd(block(0.2, elastic + " ice_elastic ice_elastic") + "run 50 post no\nwrite_restart " + file);
    const auto [size, max] = record(l);
    EXPECT_EQ(size, max - 16);
  }
  Lmp l;
  l.cmd(block_after_restart(file) + "compute h block ssph/atom rho0p branch rho\nrun 0 post no");
  const auto h0 = l.gather("c_h", 3);
  int elastic_at_rho0 = 0, compacted = 0, other = 0;
  for (std::size_t i = 0; i < h0.size(); i += 3) {
    if (h0[i + 2] == 0.0) continue;    // outside the group
    if (h0[i + 1] == 0.0 && h0[i] == 100.0) elastic_at_rho0++;
    else if (h0[i + 1] == 1.0 && h0[i] > 100.0 && h0[i] < h0[i + 2]) compacted++;
    else other++;
  }
  std::printf("porous start from an elastic restart: %d atoms elastic at rho0' = 100, %d compacted, %d else\n",
              elastic_at_rho0, compacted, other);
  EXPECT_GT(elastic_at_rho0, 0);
  EXPECT_EQ(other, 0);
  l.cmd("fix push right move linear -0.2 0 0 units box\nrun 750 post no");
  const auto h = l.gather("c_h", 3);
  double r1 = 0.0;
  for (std::size_t i = 0; i < h.size(); i += 3) r1 = std::max(r1, h[i]);
  EXPECT_GT(r1, 101.0);    // compacted: the history is carried again
  std::remove(file.c_str());
}

// The restart record names its layout and the laws of its scene: read into a
// scene of other laws, what the file holds and the scene has no use for, and
// the reverse, are named in the log (here the plastic work, without fix
// ssph/vonmises), and a material whose EOS is another law than the file's is
// refused -- its atoms' history would be read as the other law's.
TEST(Porous, RestartNamesTheLawsThatDiffer)
{
  const std::string file = "ssph_test_laws.restart." + std::to_string(getpid());
  {
    Lmp l;
    l.cmd(block(0.2) + "run 20 post no\nwrite_restart " + file);
  }
  const std::string without_yield = "read_restart " + file + "\npair_style ssph\npair_coeff * * " + ICE +
                                    " ice ice_plastic h 0.065\nneighbor 0.015 bin\nfix state block ssph\nrun 0 post no";
  const std::string line = ssph_test::log_of(without_yield, "Fix ssph: the restart file's laws");
  EXPECT_NE(line.find("(ice: eos sirono; ice_plastic: eos linear, strength constant; ssph/vonmises yield) and "
                      "this scene's (ice: eos sirono; ice_plastic: eos linear, strength constant) differ: not read: "
                      "ssph:w_plastic"),
            std::string::npos)
      << line;
  // the same laws: no line
  EXPECT_EQ(ssph_test::log_of(block_after_restart(file) + "run 0 post no", "Fix ssph: the restart file's laws"), "");
  // the material ice of another law
  const std::string other = "ssph_test_laws." + std::to_string(getpid()) + ".ssph";
  std::ofstream(other) << "# UNITS: si\nmaterial ice\n  density 100\n  eos linear\n  bulk_modulus 6e5\n"
                          "  shear_modulus 3e5\nend\nmaterial ice_plastic\n  density 100\n  eos linear\n"
                          "  bulk_modulus 6e5\nend\n";
  Lmp l;
  const std::string msg = error_message(l, "read_restart " + file + "\npair_style ssph\npair_coeff * * " + other +
                                               " ice ice_plastic h 0.065\nneighbor 0.015 bin\nfix state block ssph\n"
                                               "run 0 post no");
  EXPECT_NE(msg.find("Fix ssph: the restart file's material ice has eos sirono, this scene's eos linear"),
            std::string::npos)
      << msg;
  std::remove(file.c_str());
  std::remove(other.c_str());
}

// The compaction and tensile work of a step is a trapezoid over the pressure
// before and after it (ssph::irreversible_work): the pressure before must be
// the atom's own, also when atom_modify sort reorders the atoms between the
// steps.  The porous head-on collision at 10 m/s (compaction from the contact
// on, tensile yield as the bodies rebound), 300 steps, once sorted on every
// step and once never: the atoms meet the same sums in another order, so the
// runs differ at round-off (measured: below 1e-14 of the tallies); the
// pressure of the slot's previous atom instead moves the tallies by 1e-3 and
// more.  Bound 1e-12 of the compaction work.
TEST(Porous, IrreversibleWorkDoesNotDependOnSorting)
{
  auto run = [](const char *sort) {
    Lmp l;
    const double a = 0.2235;
    char buf[1024];
    std::snprintf(buf, sizeof(buf),
                  "atom_modify sort %s\npair_style ssph\npair_coeff * * %s ice ice_600_600 h %.17g\n"
                  "neighbor %g bin\nneigh_modify every 1 delay 0 check yes\n"
                  "fix state all ssph\nfix yield all ssph/vonmises\ntimestep 2e-4\n"
                  "variable wc equal f_state[3]\nvariable wt equal f_state[4]\nrun 300 post no\n",
                  sort, ICE.c_str(), 1.3 * a / std::sqrt(2.0), 0.2 * a);
    l.cmd(ssph_test::two_spheres(a, 0.5, 10, 0) + buf);
    return std::make_pair(l.variable("wc"), l.variable("wt"));
  };
  const auto sorted = run("1 0.0"), unsorted = run("0 0.0");
  std::printf("compaction work sorted %.15g, unsorted %.15g; tensile %.15g, %.15g\n", sorted.first, unsorted.first,
              sorted.second, unsorted.second);
  EXPECT_GT(sorted.first, 0.0);
  EXPECT_GT(sorted.second, 0.0);    // the scene does yield in tension
  EXPECT_NEAR(sorted.first, unsorted.first, 1e-12 * sorted.first);
  EXPECT_NEAR(sorted.second, unsorted.second, 1e-12 * sorted.first);
}

// A restart file of SSPH 1.0.0 (unittest/golden/legacy_1.0.0: written by that
// version with in.write there, before restart files named their layout) is
// read with that version's fixed layout: its continuation of 20 steps equals
// the continuation 1.0.0 itself ran, per atom (position, velocity, density,
// the porous history rho0' and branch, S, the compaction, tensile and plastic
// work) and in the ledger (heat, compaction, tensile, stress-rate and plastic
// work, the total).  The two versions run the same arithmetic (the golden
// matrix passed through the change unchanged): bound 1e-12 of each column's
// largest value, the golden scenes' tolerance.  fix ssph/vonmises kept the
// plastic work per atom in 1.0.0: fix ssph takes it over from that fix's
// record; the log names the file's version and layout.
TEST(Restart, ReadsAVersion100File)
{
  const std::string dir = std::string(SSPH_GOLDEN_DIR) + "/legacy_1.0.0";
  Lmp l;
  l.cmd("read_restart " + dir + "/restart.1.0.0\n"
        "pair_style ssph correction consistent viscosity switched\n"
        "pair_coeff * * " + ICE + " ice ice h 0.18384776310850234\n"
        "neighbor 0.04 bin\nneigh_modify every 1 delay 0 check yes\n"
        "fix state all ssph\nfix yield all ssph/vonmises form benz\n"
        "compute s all ssph/atom rho rho0p branch sxx syy szz sxy sxz syz wcompact wtensile wplastic\n"
        "run 20 post no\n"
        "variable ke equal ke\nvariable e1 equal f_state[1]\nvariable e3 equal f_state[3]\n"
        "variable e4 equal f_state[4]\nvariable e5 equal f_state[5]\nvariable e9 equal f_state[9]\n"
        "variable e10 equal f_state[10]");
  // the reference: id x y z vx vy vz and the 12 columns, sorted by id
  std::ifstream in(dir + "/reference.dump");
  std::string line;
  for (int k = 0; k < 9; k++) std::getline(in, line);
  std::vector<std::vector<double>> ref;
  while (std::getline(in, line)) {
    std::istringstream w(line);
    std::vector<double> row;
    double v;
    while (w >> v) row.push_back(v);
    ref.push_back(row);
  }
  ASSERT_EQ(ref.size(), 224u);
  const int N = 18;
  const auto x = l.gather("x", 3), v = l.gather("v", 3), s = l.gather("c_s", 12);
  std::vector<double> scale(N, 0.0), worst(N, 0.0);
  for (const auto &r : ref)
    for (int c = 0; c < N; c++) scale[c] = std::max(scale[c], std::fabs(r[c + 1]));
  for (const auto &r : ref) {
    const int i = static_cast<int>(r[0]) - 1;    // (gather orders by ID)
    for (int c = 0; c < N; c++) {
      const double mine = c < 3 ? x[3 * i + c] : c < 6 ? v[3 * i + c - 3] : s[12 * i + c - 6];
      worst[c] = std::max(worst[c], std::fabs(mine - r[c + 1]) / std::max(scale[c], 1e-300));
    }
  }
  const char *names[N] = {"x", "y", "z", "vx", "vy", "vz", "rho", "rho0p", "branch", "sxx", "syy",
                          "szz", "sxy", "sxz", "syz", "wcompact", "wtensile", "wplastic"};
  double all = 0.0;
  for (int c = 0; c < N; c++) {
    EXPECT_LE(worst[c], 1e-12) << names[c];
    all = std::max(all, worst[c]);
  }
  EXPECT_GT(scale[15], 0.0) << "the file's atoms compacted (wcompact > 0)";
  EXPECT_GT(scale[17], 0.0) << "and yielded (wplastic > 0)";
  // the ledger: ke, heat, compaction, tensile, stress-rate and plastic work, the total, of 1.0.0's continuation
  std::ifstream th(dir + "/reference.thermo");
  std::getline(th, line);
  std::getline(th, line);
  std::istringstream w(line);
  double step, ke, e1, e3, e4, e5, e9, e10;
  w >> step >> ke >> e1 >> e3 >> e4 >> e5 >> e9 >> e10;
  EXPECT_NEAR(l.variable("ke"), ke, 1e-12 * ke);
  EXPECT_NEAR(l.variable("e1"), e1, 1e-12 * std::fabs(e1));
  EXPECT_NEAR(l.variable("e3"), e3, 1e-12 * std::fabs(e3));
  EXPECT_NEAR(l.variable("e4"), e4, 1e-12 * ke);
  EXPECT_NEAR(l.variable("e5"), e5, 1e-10 * ke);
  // (1.0.0's element 9 was the sum over the atoms, this version's the tally: the same to round-off)
  EXPECT_NEAR(l.variable("e9"), e9, 1e-12 * e9);
  EXPECT_NEAR(l.variable("e10"), e10, 1e-12 * e10);
  std::printf("1.0.0 restart continued: largest relative difference %.2g (per atom), ledger %.3g %.3g %.3g "
              "%.3g, total %.3g\n",
              all, l.variable("e1") - e1, l.variable("e3") - e3, l.variable("e5") - e5, l.variable("e9") - e9,
              l.variable("e10") - e10);
  // the log says what it read: the file's version, and, read into an elastic scene, the porous
  // history and work the scene has no use for
  const std::string log = ssph_test::log_of("read_restart " + dir + "/restart.1.0.0\n"
                                            "pair_style ssph correction consistent viscosity switched\n"
                                            "pair_coeff * * " + ICE + " ice_elastic ice_elastic h 0.18384776310850234\n"
                                            "neighbor 0.04 bin\nfix state all ssph\nrun 0 post no",
                                            "Fix ssph: the restart file");
  EXPECT_NE(log.find("written by SSPH 1.0.0, read by SSPH " SSPH_VERSION), std::string::npos) << log;
  EXPECT_NE(log.find("laws (SSPH 1.0.0 names none) and this scene's (ice_elastic: eos linear) differ: not read: "
                     "ssph:eos ssph:w_compaction ssph:w_tensile"),
            std::string::npos)
      << log;
}

// The per-atom table's widths follow the scene's laws (ssph_peratom.h): an
// array of columns widened keeps the columns both widths have and starts the
// new ones at the array's initial value (a law with a third history value
// joining a scene of two-value laws); narrowed, it keeps the first; off, it
// holds no memory and leaves the records; on again, it starts afresh.  Its
// restart layout names each array with its width.
TEST(PerAtom, WidthsFollowTheLaws)
{
  Lmp l;
  l.cmd(std::string("units si\nregion box block 0 1 0 1 0 1 units box\ncreate_box 1 box\n"));
  LAMMPS_NS::SSPHPerAtom table;
  double *a = nullptr, **h = nullptr;
  table.add(a, "test:a", LAMMPS_NS::SSPHPerAtom::EXCHANGE | LAMMPS_NS::SSPHPerAtom::RESTART, 7.0);
  table.add(h, 2, "test:h", LAMMPS_NS::SSPHPerAtom::EXCHANGE | LAMMPS_NS::SSPHPerAtom::RESTART, -1.0);
  auto *memory = l.lmp->memory;
  table.grow(memory, 4);
  for (int i = 0; i < 4; i++) {
    h[i][0] = 10.0 * i;
    h[i][1] = 10.0 * i + 1;
  }
  EXPECT_EQ(table.layout(LAMMPS_NS::SSPHPerAtom::RESTART), "test:a 1 test:h 2");
  for (int i = 0; i < 4; i++) a[i] = i;
  EXPECT_EQ(table.use("test:h", true, memory, 3), 2);    // widened: two columns kept
  for (int i = 0; i < 4; i++) {
    EXPECT_EQ(a[i], i) << "another array unchanged";
    EXPECT_EQ(h[i][0], 10.0 * i);
    EXPECT_EQ(h[i][1], 10.0 * i + 1);
    EXPECT_EQ(h[i][2], -1.0);
  }
  EXPECT_EQ(table.size(LAMMPS_NS::SSPHPerAtom::RESTART), 4);
  EXPECT_EQ(table.layout(LAMMPS_NS::SSPHPerAtom::RESTART), "test:a 1 test:h 3");
  EXPECT_EQ(table.use("test:h", true, memory, 3), -1);    // as it was
  EXPECT_EQ(table.use("test:h", true, memory, 1), 1);     // narrowed: the first kept
  EXPECT_EQ(h[3][0], 30.0);
  EXPECT_EQ(table.layout(LAMMPS_NS::SSPHPerAtom::RESTART), "test:a 1 test:h 1");
  EXPECT_EQ(table.use("test:h", false, memory), 0);       // off
  EXPECT_EQ(h, nullptr);
  EXPECT_EQ(table.size(LAMMPS_NS::SSPHPerAtom::RESTART), 1);
  EXPECT_EQ(table.use("test:h", true, memory, 2), 0);     // on again: afresh
  for (int i = 0; i < 4; i++) {
    EXPECT_EQ(h[i][0], -1.0);
    EXPECT_EQ(h[i][1], -1.0);
  }
  // a record of another layout is read by name and width
  std::vector<double> rec = {5.0, 1.0, 2.0, 3.0, 9.0};    // test:h 3 (another width: skipped), test:a 1
  table.unpack_layout({{"test:h", 3}, {"test:a", 1}}, LAMMPS_NS::SSPHPerAtom::RESTART, 0, rec.data() + 1);
  EXPECT_EQ(a[0], 9.0);
  EXPECT_EQ(h[0][0], -1.0);
  std::string dropped, missing;
  table.compare_layout({{"test:h", 3}, {"test:b", 1}}, LAMMPS_NS::SSPHPerAtom::RESTART, dropped, missing);
  EXPECT_EQ(dropped, " test:h (3 values, here 2) test:b");
  EXPECT_EQ(missing, " test:a");
  table.destroy(memory);
}

// Quasi-static piston compression of the porous silica dust of Geretshauser
// et al. (2010; potentials/dust.ssph): a block of RBD dust (phi = 0.15, 11 x 4
// x 4 particles) between a fixed and a moving piston at 0.01 m/s, periodic
// laterally, to the geometric filling factor phi_geo = M/(rho_s V) = 0.18.
// The block's mean pressure follows Guettler's Sigma, written here from the
// paper, at the block's mean density within 1 % (the bound; measured
// 0.6 %: the compaction waves run at 0.42-0.52 m/s, 40-50 times the piston);
// against Sigma of phi_geo within 5 % (measured 3.5 % low: the gaps between
// block and pistons stay near their initial width, so the block is 0.6-0.8 %
// denser than M/V, and dln Sigma/dln rho = 5.4-7 turns that into 3-5 % of
// Sigma); the mean density follows M/V within 1 % (measured 0.8 %, the gaps).
// The viscosity acts on every approaching pair: the switched one never acts
// here (no pair approaches faster than the compaction speed), the block rings,
// and its continuity density drifts above M/V from phi_geo = 0.17 on (+8.6 % at
// 0.1875; doc/validation.md).  Then the piston is withdrawn until p = 0: the
// slope of p against the block's mean density while every particle is
// elastic, between 70 % and 30 % of the maximum pressure, is K(rho0')/rho0' of
// the mean rho0' with Geretshauser's K(phi) = K0 (phi/0.15)^4 (measured
// -0.4 %, bound 1.5 %: rho0' is not uniform over the block -- its boundary
// layers compact less -- so the modulus of the mean rho0' is the block's only
// nearly; gamma = 3 would be 9 % off).
TEST(Porous, DustPistonTracesSigmaAndUnloadsAtK)
{
  const std::string DUST = SSPH_POTENTIALS "/dust.ssph";
  Lmp l;
  l.cmd(piston_block({DUST + " silica_rbd silica_rbd", 300.0, "ssph viscosity standard", 0.01, 1.0e-3}) +
        "thermo 1000\n");
  auto phigeo = [&] { return l.variable("rhogeo") / 2000.0; };    // M/(rho_s V)
  auto guettler = [](double phi) {
    return 260.0 * std::pow((0.58 - 0.12) / (0.58 - phi) - 1.0, 0.58 * std::log(10.0));
  };
  auto K = [](double rho) { return 4.5e3 * std::pow(rho / 2000.0 / 0.15, 4.0); };
  double worst_p = 0.0, worst_rho = 0.0, worst_geo = 0.0;
  int nsample = 0;
  while (phigeo() < 0.18) {
    l.cmd("run 250 post no");
    const double phi = phigeo(), p = l.variable("p"), rho = l.variable("rho");
    worst_rho = std::max(worst_rho, std::fabs(rho / (2000.0 * phi) - 1.0));
    if (phi > 0.152) {
      worst_p = std::max(worst_p, std::fabs(p / guettler(rho / 2000.0) - 1.0));
      worst_geo = std::max(worst_geo, std::fabs(p / guettler(phi) - 1.0));
      nsample++;
    }
  }
  const double p_max = l.variable("p");
  std::printf("dust compressed to phi_geo = %.4f (p = %.1f Pa): max |p/Sigma(rho) - 1| = %.4f over %d "
              "samples; max |p/Sigma(phi_geo) - 1| = %.4f; max |rho/rho_geo - 1| = %.4f\n",
              phigeo(), p_max, worst_p, nsample, worst_geo, worst_rho);
  EXPECT_GE(nsample, 30);
  EXPECT_LT(worst_p, 0.01);
  EXPECT_LT(worst_geo, 0.05);
  EXPECT_LT(worst_rho, 0.01);

  // unload: withdraw slowly, sampling p and rho while every particle is elastic
  l.cmd("unfix push\nfix pull right move linear 0.002 0 0 units box");
  double p1 = 0, r1 = 0, p2 = 0, r2 = 0, x1 = 0;
  for (int k = 0; k < 200 && l.variable("p") > 0.0; k++) {
    l.cmd("run 100 post no");
    const double p = l.variable("p");
    if (l.variable("bmax") != 0.0) continue;
    if (p < 0.7 * p_max && p1 == 0.0) {
      p1 = p;
      r1 = l.variable("rho");
      x1 = l.variable("rho0p");
    }
    if (p < 0.3 * p_max && p2 == 0.0) {
      p2 = p;
      r2 = l.variable("rho");
    }
  }
  ASSERT_GT(p1, 0.0);
  ASSERT_GT(p2, 0.0);
  const double slope = (p1 - p2) / (r1 - r2), expect = K(x1) / x1;
  std::printf("unloading slope %.2f against K(rho0')/rho0' = %.2f (rho0' %.2f): %.4f\n", slope, expect, x1,
              slope / expect - 1.0);
  EXPECT_NEAR(slope / expect, 1.0, 0.015);
  EXPECT_EQ(l.variable("bmax"), 0.0) << "every particle elastic while unloading";
}

// The P-alpha test ice (ice_porous_palpha: distension 1.5, the quadratic crush
// curve from p_e = 600 Pa to p_s = 1.2e5 Pa on its Tillotson matrix) in the
// piston block, pushed at 0.1 m/s, quasi-static compaction: alpha is the crush
// curve at the highest pressure a particle has felt (p_peak, followed every
// step) plus the elastic regime's path from there, d alpha/dp = alpha^2 (1 -
// 1/h^2)/K_0 (Jutzi, Benz & Michel 2008).  Every particle at every sample
// lies on that path within 0.15 % of alpha_0 - 1 (bound 0.4 %: the elastic
// step is explicit in p and the test's slope a two-point mean; without the
// elastic regime, 10.7 %), and the block's mean alpha on the curve at its
// particles' peaks within 0.97 % (the elastic rise, ~1.3e-7/Pa times the
// ~4e4 Pa the ringing unloads; bound 2 %, the 1 % being the path's).
// Against the curve at the current pressure the mean lies up to 16.5 % below
// (a reading: the block rings from p ~ 4e4 Pa on, and the curve traces the
// peak, not the present).  No particle's (p, alpha) lies above the curve
// (3e-15; bound 1e-9: the step bounds alpha by the curve at its own
// pressure).  Withdrawn, the block stays compacted: <alpha> moves by -0.6 % of
// alpha_0 - 1 (its far end still compacting as the withdrawal starts; the
// elastic rise about +0.9 %), bound 3 % (pores reopening along the curve:
// ~100 %).  One particle's compaction: PAlpha.QuasiStaticCompactionTracesTheCrushCurve.
TEST(Porous, PAlphaPistonTracesTheCrushCurve)
{
  const std::string file = SSPH_POTENTIALS "/elastic.ssph";
  Lmp l;
  // (each particle's peak pressure: fix ave/atom holds this step's p, which
  // store/state, defined after it, folds into the maximum)
  l.cmd(piston_block({file + " ice_porous_palpha ice_elastic", 100.0, "ssph viscosity standard", 0.1, 1.0e-4}) +
        "compute a block ssph/atom alpha\ncompute am block reduce ave c_a\nvariable alpha equal c_am\n"
        "fix now block ave/atom 1 1 1 c_s[2]\nvariable peak atom ternary(f_now>f_peak,f_now,f_peak)\n"
        "fix peak block store/state 1 v_peak\n"
        "thermo 1000\nrun 0 post no\n");
  // the material's numbers (potentials/elastic.ssph): the matrix's K_0 = A, c_0 = sqrt(A/rho_s0)
  const double alpha0 = 1.5, pe = 600.0, ps = 1.2e5, A = 9.0e5;
  const ssph::PAlphaParams q{alpha0, alpha0, pe, ps, std::sqrt(A / (alpha0 * 100.0)), 60.0, A};
  double off_now = 0.0, off_peak = 0.0, off_path = 0.0, above = 0.0;
  int nsample = 0;
  while (l.variable("p") < 0.8 * ps) {
    l.cmd("run 200 post no");
    const double p = l.variable("p");
    if (p < 2.0 * pe || p > 0.8 * ps) continue;
    const auto a = l.gather("c_a", 1), st = l.gather("c_s", 4), peak = l.gather("f_peak", 1);
    double sum_now = 0.0, sum_peak = 0.0;
    int n = 0;
    for (std::size_t i = 0; i < a.size(); i++) {
      if (a[i] == 0.0) continue;    // (a piston's)
      const double pi = st[4 * i + 1], ac = ssph::palpha_crush(q, peak[i]);
      const double slope = 0.5 * (ssph::palpha_elastic_slope(q, a[i]) + ssph::palpha_elastic_slope(q, ac));
      sum_now += a[i] - ssph::palpha_crush(q, pi);
      sum_peak += a[i] - ac;
      off_path = std::max(off_path, std::fabs(a[i] - ac - slope * (pi - peak[i])) / (alpha0 - 1.0));
      above = std::max(above, a[i] - ssph::palpha_crush(q, pi));
      n++;
    }
    off_now = std::max(off_now, std::fabs(sum_now) / n / (alpha0 - 1.0));
    off_peak = std::max(off_peak, std::fabs(sum_peak) / n / (alpha0 - 1.0));
    nsample++;
  }
  const double alpha_max = l.variable("alpha");
  std::printf("P-alpha block, %d samples, of alpha_0 - 1: largest |alpha - alpha_c(p_peak) - elastic path| %.3g, "
              "|<alpha - alpha_c(p_peak)>| %.4f, |<alpha - alpha_c(p)>| %.4f; alpha above the curve %.3g; "
              "compacted to <alpha> %.4f\n",
              nsample, off_path, off_peak, off_now, above, alpha_max);
  EXPECT_GE(nsample, 20);
  EXPECT_LT(above, 1e-9);
  EXPECT_LT(off_path, 0.004);
  EXPECT_LT(off_peak, 0.02);
  l.cmd("unfix push\nfix pull right move linear 0.1 0 0 units box");
  for (int k = 0; k < 600 && l.variable("p") > 0.0; k++) l.cmd("run 100 post no");
  const double rise = (l.variable("alpha") - alpha_max) / (alpha0 - 1.0);
  std::printf("unloaded to p %.4g Pa: <alpha> %.5f, risen by %.4f of alpha_0 - 1\n", l.variable("p"),
              l.variable("alpha"), rise);
  EXPECT_LE(l.variable("p"), 0.0);
  EXPECT_LT(std::fabs(rise), 0.03);
}
