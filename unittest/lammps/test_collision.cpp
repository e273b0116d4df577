// SPDX-License-Identifier: GPL-2.0-only
// A reduced head-on collision with the scene of examples/collisions.
#include "ssph_lammps.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

using ssph_test::Lmp;

// Two 0.5 m spheres of the paper's ice (about 190 particles each at the quick
// lattice) collide head-on at 20 m/s; 0.1 s after contact:
// - Q decreases after contact: the kinetic energy goes into plastic work; a
//   rise is allowed only at the level of the elastic energy that can flow
//   back, Sigma/K ~ 1e-3 of the initial energy (bound 2e-3 per 20 steps);
// - linear momentum is conserved to round-off (1e-12 of one body's momentum);
// - nothing is NaN;
// - the mean density of the remnant stays between rho0 and the density at
//   which Sigma reaches the stagnation pressure rho0 vimp^2, which no part
//   of the impact exceeds: rho0 (rho0 vimp^2 / Sigma0)^(1/6) = 201 kg/m^3.
TEST(Collision, ReducedHeadOn)
{
  const std::string name = "ssph_test_collision";
  double img[3];
  {
    Lmp l;
    l.cmd("variable res index quick\nvariable R1 index 0.5\nvariable R2 index 0.5\n"
          "variable vimp index 20.0\nvariable b index 0.0\nvariable tend index 0.1\n"
          "variable name index " + name + "\ninclude " SSPH_EXAMPLES "/collisions/in.collision");
    img[0] = l.variable("img_lo");
    img[1] = l.variable("img_mid");
    img[2] = l.variable("img_hi");
  }
  // the picture's colour range [kg/m^3]: 0.9 rho0, rho0 of the material
  // (ice.ssph: 100 kg/m^3) and the largest density of the end state
  double rho_max = 0.0;
  {
    std::ifstream dump(name + ".final.dump");
    std::string line;
    bool atoms = false;
    while (std::getline(dump, line)) {
      if (line.rfind("ITEM: ATOMS", 0) == 0) {
        atoms = true;
        continue;
      }
      if (!atoms) continue;
      std::istringstream s(line);
      double v[10];
      for (double &x : v) s >> x;
      rho_max = std::max(rho_max, v[9]);    // id type mass x y z vx vy vz rho
    }
  }
  std::printf("picture colours: %.6g %.6g %.6g kg/m^3, largest density %.6g kg/m^3\n", img[0], img[1], img[2], rho_max);
  EXPECT_NEAR(img[1], 100.0, 1e-10);
  EXPECT_NEAR(img[0], 90.0, 1e-10);
  EXPECT_GT(rho_max, 110.0);    // compacted beyond 1.1 rho0: the top colour is the data's
  EXPECT_NEAR(img[2], rho_max, 1e-5 * img[2]);    // the dump prints 6 digits
  std::ifstream in(name + ".q.dat");
  ASSERT_TRUE(in.good());
  std::string line;
  std::vector<double> t, Q, rho;
  double pmax = 0.0;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream s(line);
    double v[9];
    for (double &x : v) s >> x;
    for (double x : v) ASSERT_TRUE(std::isfinite(x));
    t.push_back(v[0]);
    Q.push_back(v[1]);
    rho.push_back(v[8]);
    pmax = std::max(pmax, std::sqrt(v[2] * v[2] + v[3] * v[3] + v[4] * v[4]));
  }
  std::ifstream meta(name + ".meta");
  std::string key;
  double p0 = 0.0;
  meta >> key >> p0;
  ASSERT_EQ(key, "p0");
  ASSERT_GT(Q.size(), 20u);
  double rise = 0.0;
  for (std::size_t k = 1; k < Q.size(); k++)
    if (t[k - 1] >= 0.0) rise = std::max(rise, Q[k] - Q[k - 1]);
  std::printf("reduced head-on: Q(end) %.4f, largest rise of Q after contact %.2g, momentum drift %.2g, "
              "mean density %.1f\n", Q.back(), rise, pmax / p0, rho.back());
  EXPECT_LT(Q.back(), 0.5);
  EXPECT_LT(rise, 2e-3);
  EXPECT_LT(pmax / p0, 1e-12);
  EXPECT_GT(rho.back(), 100.0);
  EXPECT_LT(rho.back(), 100.0 * std::pow(100.0 * 400.0 / 600.0, 1.0 / 6.0));
  for (const char *ext : {".q.dat", ".meta", ".final.dump", ".ke0"}) std::remove((name + ext).c_str());
  std::system(("rm -f " + name + ".*.png").c_str());
}

// A collision run continued from a restart file (the campaign resumes long
// runs so) gives the same Q(t) as the uninterrupted run: the restart keeps
// the SPH state, the adaptive step and the reference energy (<name>.ke0).
// Measured: Q and time to 2e-14 relative (round-off: the step's time is
// summed anew from the restart); bound 1e-12 relative.  The same with the
// sound speed halved from 0.02 s after contact on (sound_late 0.5): the
// restart file, written after the switch, holds the stiffness of the state,
// and in.collision resumes at the late sound speed.
TEST(Collision, ResumeFromRestart)
{
  for (const std::string late : {"", "variable sound_late index 0.5\nvariable t_late index 0.02\n"}) {
    SCOPED_TRACE(late.empty() ? "full sound speed" : "late sound speed");
    const std::string vars = "variable res index quick\nvariable R1 index 0.5\nvariable R2 index 0.5\n"
                             "variable vimp index 20.0\nvariable b index 0.0\n" + late;
    // the rows of a Q(t) file as scripts/collision_analysis.py reads them: a
    // resumed run writes again the rows the interrupted run wrote after its
    // restart step, and a row supersedes earlier rows at the same or a later time
    auto rows = [](const std::string &file) {
      std::ifstream in(file);
      std::string line;
      std::vector<std::vector<double>> q;
      while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') continue;
        std::istringstream s(line);
        std::vector<double> v;
        double x;
        while (s >> x) v.push_back(x);
        while (!q.empty() && q.back()[0] >= v[0]) q.pop_back();
        q.push_back(v);
      }
      return q;
    };
    {
      Lmp l;
      l.cmd(vars + "variable tend index 0.04\nvariable restart_every index 50\nvariable name index ssph_test_rs\n"
            "include " SSPH_EXAMPLES "/collisions/in.collision");
    }
    // the newer of the two restart files (written every 50 steps)
    namespace fs = std::filesystem;
    const std::string newest = fs::last_write_time("ssph_test_rs.restart.1") >
            fs::last_write_time("ssph_test_rs.restart.2") ? "ssph_test_rs.restart.1" : "ssph_test_rs.restart.2";
    {
      Lmp l;
      l.cmd(vars + "variable tend index 0.08\nvariable name index ssph_test_rs\n"
            "variable resume index " + newest + "\n"
            "include " SSPH_EXAMPLES "/collisions/in.collision");
      // it did resume (a run started afresh would also match the straight one):
      // the bodies came from the restart file and Q(t) was appended to
      EXPECT_EQ(l.variable("resuming"), 1.0);
      std::ifstream in("ssph_test_rs.q.dat");
      std::string line;
      int titles = 0;
      while (std::getline(in, line)) titles += !line.empty() && line[0] == '#';
      EXPECT_EQ(titles, 2);
    }
    {
      Lmp l;
      l.cmd(vars + "variable tend index 0.08\nvariable name index ssph_test_straight\n"
            "include " SSPH_EXAMPLES "/collisions/in.collision");
    }
    // Q(t) of the resumed run holds both parts: the straight run's times
    const auto qa = rows("ssph_test_rs.q.dat"), qb = rows("ssph_test_straight.q.dat");
    ASSERT_GT(qa.size(), 2u);
    ASSERT_EQ(qa.size(), qb.size());
    for (std::size_t k = 0; k < qa.size(); k++) EXPECT_NEAR(qa[k][0], qb[k][0], 1e-12) << "row " << k;
    const auto &a = qa.back(), &b = qb.back();
    ASSERT_EQ(a.size(), 18u);
    ASSERT_EQ(b.size(), 18u);
    std::printf("resumed vs straight at t = %.4f: Q %.15g vs %.15g, rho %.15g vs %.15g, compaction %.15g vs %.15g\n",
                a[0], a[1], b[1], a[8], b[8], a[13], b[13]);
    EXPECT_NEAR(a[0] / b[0], 1.0, 1e-12);
    EXPECT_NEAR(a[1] / b[1], 1.0, 1e-12);
    EXPECT_NEAR(a[8] / b[8], 1.0, 1e-12);
    // the energy partition continues across the restart (elastic parts, plastic
    // work, heat, compaction: tallies of fix ssph and fix ssph/vonmises), to
    // the round-off of the re-sorted sums; the tensile work is 0 here
    for (int k = 9; k < 14; k++) EXPECT_NEAR(a[k] / b[k], 1.0, 1e-10) << "column " << k;
    EXPECT_GT(a[13], 0.01);    // compaction has started
    // the elastic energy the switch took out (0 without it), the same after the resume
    if (late.empty()) {
      EXPECT_EQ(a[15], 0.0);
    } else {
      EXPECT_GT(a[15], 1e-4);
      EXPECT_NEAR(a[15] / b[15], 1.0, 1e-10);
    }
    // the stress-rate law's term (fix ssph's element 5, kept in the restart file) continues too
    EXPECT_NE(b[16], 0.0);
    EXPECT_NEAR(a[16], b[16], 1e-10 * std::fabs(b[16]));
    std::system("rm -f ssph_test_rs.* ssph_test_straight.*");
  }
}
