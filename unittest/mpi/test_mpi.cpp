// SPDX-License-Identifier: GPL-2.0-only
// MPI layer: run under "mpirun -np 2".  The same scene on 2 ranks and on 1
// rank (rank 0 alone, MPI_COMM_SELF) must agree.
#include "ssph_lammps.h"
#include "slab_scene.h"

#include "comm.h"
#include "update.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

using ssph_test::Lmp;
using ssph_test::max_rel_diff;

namespace {

const std::string MAT = SSPH_POTENTIALS "/elastic.ssph";

// Two elastic spheres collide across the processor boundary at x = 0, so
// atoms migrate between ranks and interact through ghosts.
std::string scene(int nsteps, const std::string &options = "")
{
  const double a = 0.16;
  char buf[1024];
  std::snprintf(buf, sizeof(buf),
                "pair_style ssph %s\npair_coeff * * %s ice_elastic ice_elastic h %.17g\n"
                "neighbor 0.03 bin\nneigh_modify every 1 delay 0 check yes\n"
                "fix state all ssph\nfix dt all ssph/adjust_dt 0.3\n"
                "compute s all ssph/atom rho sxx syy szz sxy sxz syz\n"
                "run %d post no\n",
                options.c_str(), MAT.c_str(), 1.3 * a / std::sqrt(2.0), nsteps);
  // "processors" must come before the box exists
  return "processors * 1 1\n" + ssph_test::two_spheres(a, 0.4, 15, 1, 0.15, 0.05) + buf;
}

}    // namespace

// 1 vs 2 ranks differ only in the order of the neighbour sums (round-off,
// ~1e-16 per operation) which the dynamics amplifies over the 300 steps of
// contact; the measured difference is 1e-13 to 1e-11 (it depends chaotically
// on the scene).  A missing ghost update or a
// lost reverse-communicated term shows up at 1e-3 or more, so 1e-9 separates.
TEST(MPI, OneVsTwoRanks)
{
  int me, nprocs;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  MPI_Comm_size(MPI_COMM_WORLD, &nprocs);
  ASSERT_EQ(nprocs, 2) << "run this test with mpirun -np 2";

  std::vector<double> x2, v2, s2;
  double t2;
  int nlocal_min;
  {
    Lmp l(MPI_COMM_WORLD);
    l.cmd(scene(300));
    ASSERT_EQ(l.lmp->comm->nprocs, 2);
    x2 = l.gather("x", 3);
    v2 = l.gather("v", 3);
    s2 = l.gather("c_s", 7);
    t2 = l.time();
    int n = l.lmp->atom->nlocal;
    MPI_Allreduce(&n, &nlocal_min, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
  }
  EXPECT_GT(nlocal_min, 100) << "both ranks own atoms";

  double diff[4] = {0, 0, 0, 0};
  if (me == 0) {
    Lmp l(MPI_COMM_SELF);
    l.cmd(scene(300));
    const double t1 = l.time();
    diff[0] = max_rel_diff(x2, l.gather("x", 3));
    diff[1] = max_rel_diff(v2, l.gather("v", 3));
    diff[2] = max_rel_diff(s2, l.gather("c_s", 7));
    diff[3] = std::fabs(t1 - t2) / t2;
    std::printf("1 vs 2 ranks: max rel. difference x %.3g v %.3g rho/S %.3g time %.3g\n", diff[0],
                diff[1], diff[2], diff[3]);
  }
  MPI_Bcast(diff, 4, MPI_DOUBLE, 0, MPI_COMM_WORLD);
  EXPECT_LT(diff[0], 1e-9);
  EXPECT_LT(diff[1], 1e-9);
  EXPECT_LT(diff[2], 1e-9);
  EXPECT_LT(diff[3], 1e-9);
}

// Per-atom masses from fix property/atom rmass, which does not send them to
// the ghosts (no "ghost yes"): pair ssph sends them itself.  The scene above
// with per-atom masses (of the per-type value) on 2 ranks against per-type
// masses on 1 rank: the same to round-off as above (measured 1e-13; with the
// ghosts' masses left unset the kinetic energy after 150 steps was 72 % off).
// A restart file of SSPH 1.0.0 (unittest/golden/legacy_1.0.0, written on one
// rank) read on the ranks of this run: its continuation equals 1.0.0's own to
// the golden tolerance (1e-12 of each column's largest value: the ranks sum
// in another order), and the layout it names is the same on every rank (the
// log line of an elastic scene names the porous arrays not read).
TEST(MPI, ReadsAVersion100FileOnTheseRanks)
{
  const std::string dir = std::string(SSPH_GOLDEN_DIR) + "/legacy_1.0.0";
  const std::string ice = SSPH_POTENTIALS "/ice.ssph";
  Lmp l;
  l.cmd("read_restart " + dir + "/restart.1.0.0\n"
        "pair_style ssph correction consistent viscosity switched\n"
        "pair_coeff * * " + ice + " ice ice h 0.18384776310850234\n"
        "neighbor 0.04 bin\nneigh_modify every 1 delay 0 check yes\n"
        "fix state all ssph\nfix yield all ssph/vonmises form benz\n"
        "compute s all ssph/atom rho rho0p branch sxx syy szz sxy sxz syz wcompact wtensile wplastic\n"
        "run 20 post no");
  std::ifstream in(dir + "/reference.dump");
  std::string line;
  for (int k = 0; k < 9; k++) std::getline(in, line);
  std::vector<double> ref_x, ref_s;
  while (std::getline(in, line)) {
    std::istringstream w(line);
    double v[19];
    for (double &x : v) w >> x;
    for (int k = 0; k < 3; k++) ref_x.push_back(v[1 + k]);
    for (int k = 0; k < 12; k++) ref_s.push_back(v[7 + k]);
  }
  ASSERT_EQ(ref_x.size(), 3u * 224);
  const double dx = max_rel_diff(ref_x, l.gather("x", 3)), ds = max_rel_diff(ref_s, l.gather("c_s", 12));
  if (l.lmp->comm->me == 0)
    std::printf("1.0.0 file on %d ranks: x %.2g, state %.2g of 1.0.0's continuation\n", l.lmp->comm->nprocs, dx, ds);
  EXPECT_LT(dx, 1e-12);
  EXPECT_LT(ds, 1e-12);
  const std::string log = ssph_test::log_of("read_restart " + dir + "/restart.1.0.0\n"
                                            "pair_style ssph\npair_coeff * * " + ice +
                                            " ice_elastic ice_elastic h 0.18384776310850234\n"
                                            "neighbor 0.04 bin\nfix state all ssph\nrun 0 post no",
                                            "not read:");
  if (l.lmp->comm->me == 0)
    EXPECT_NE(log.find("not read: ssph:eos ssph:w_compaction ssph:w_tensile"), std::string::npos) << log;
}

TEST(MPI, PerAtomMassesOfGhosts)
{
  int me;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  const double m = 100.0 * 0.16 * 0.16 * 0.16 / 4.0;
  std::vector<double> x2, v2;
  {
    Lmp l(MPI_COMM_WORLD);
    std::string sc = scene(300);
    const std::string at = "pair_style ssph";
    sc.insert(sc.find(at), "fix mass all property/atom rmass\nset group all mass " + std::to_string(m) + "\nmass * 1e9\n");
    l.cmd(sc);
    x2 = l.gather("x", 3);
    v2 = l.gather("v", 3);
  }
  double diff[2] = {0, 0};
  if (me == 0) {
    Lmp l(MPI_COMM_SELF);
    l.cmd(scene(300));
    diff[0] = max_rel_diff(x2, l.gather("x", 3));
    diff[1] = max_rel_diff(v2, l.gather("v", 3));
    std::printf("per-atom masses on 2 ranks vs per-type on 1: max rel. difference x %.3g v %.3g\n", diff[0], diff[1]);
  }
  MPI_Bcast(diff, 2, MPI_DOUBLE, 0, MPI_COMM_WORLD);
  EXPECT_LT(diff[0], 1e-9);
  EXPECT_LT(diff[1], 1e-9);
}

// The artificial stress (its R_i travel to the ghosts) and the energy
// bookkeeping (pairs across the rank boundary counted once, also with
// newton off): the same scene with viscosity standard and artificial stress,
// newton off, 1 vs 2 ranks.  Bound as above for x; the heat and the work of
// the artificial stress agree to 1e-9 (measured 1.5e-15 and 1.4e-13; with
// the pairs across the boundary counted on both ranks the heat is 25 % off).
TEST(MPI, ArtificialStressAndEnergyBookkeeping)
{
  int me;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  const std::string lines = "newton off\n" +
      scene(200, "viscosity standard artificial_stress 0.3 4 0.1131") +
      "variable heat equal f_state[1]\nvariable wart equal f_state[2]\nrun 0 post no\n";
  std::vector<double> x2;
  double e2[2];
  {
    Lmp l(MPI_COMM_WORLD);
    l.cmd(lines);
    x2 = l.gather("x", 3);
    e2[0] = l.variable("heat");
    e2[1] = l.variable("wart");
  }
  double diff[3] = {0, 0, 0};
  if (me == 0) {
    Lmp l(MPI_COMM_SELF);
    l.cmd(lines);
    diff[0] = max_rel_diff(x2, l.gather("x", 3));
    diff[1] = std::fabs(l.variable("heat") - e2[0]) / std::fabs(e2[0]);
    diff[2] = std::fabs(l.variable("wart") - e2[1]) / std::fabs(e2[1]);
    std::printf("artificial stress, newton off, 1 vs 2 ranks: x %.3g, heat %.3g (%.6g), work %.3g (%.6g)\n",
                diff[0], diff[1], e2[0], diff[2], e2[1]);
  }
  MPI_Bcast(diff, 3, MPI_DOUBLE, 0, MPI_COMM_WORLD);
  EXPECT_GT(e2[0], 0.0);
  EXPECT_LT(diff[0], 1e-9);
  EXPECT_LT(diff[1], 1e-9);
  EXPECT_LT(diff[2], 1e-9);
}

namespace {

// A colliding, fragmenting porous pair (the paper's ice, 20 m/s, off-centre
// b = 0.8 R, the bodies crossing the sub-domains along x) as a data file
// written on one rank, so that every decomposition reads the same atom IDs.
const std::string ICE = SSPH_POTENTIALS "/ice.ssph";
const std::string PAIR_DATA = "ssph_test_mpi_pair.data";

void write_pair_data()
{
  Lmp l(MPI_COMM_SELF);
  l.cmd(ssph_test::two_spheres(0.16, 0.4, 10.0, 0.0, 0.32, 0.0) + "write_data " + PAIR_DATA);
}

std::string porous_styles()
{
  char buf[1024];
  std::snprintf(buf, sizeof(buf),
                "pair_style ssph\npair_coeff * * %s ice ice h %.17g\n"
                "neighbor 0.03 bin\nneigh_modify every 1 delay 0 check yes\n"
                "fix state all ssph\nfix yield all ssph/vonmises\nfix dt all ssph/adjust_dt 0.3\n"
                "compute s all ssph/atom rho rho0p sxx sxy\n"
                "variable e1 equal f_state[1]\nvariable e2 equal f_state[2]\nvariable e3 equal f_state[3]\n"
                "variable e4 equal f_state[4]\nvariable e5 equal f_state[5]\nvariable e6 equal f_state[6]\n"
                "variable e7 equal f_state[7]\nvariable e8 equal f_state[8]\nvariable e9 equal f_state[9]\n"
                "variable e10 equal f_state[10]\nvariable e11 equal f_state[11]\n",
                ICE.c_str(), 1.3 * 0.16 / std::sqrt(2.0));
  return buf;
}

std::string read_pair()
{
  return "processors * 1 1\nunits si\natom_style atomic\natom_modify map array\nboundary s s s\n"
         "read_data " + PAIR_DATA + "\n";
}

// the state, the time and every energy tally of fix ssph (its global vector:
// heat, artificial-stress work, compaction, tensile, stress-rate work,
// kinetic, bulk, shear, plastic, total, softening)
struct State {
  std::vector<double> x, v, s, e;
  double t = 0.0;
};

State state_of(Lmp &l)
{
  std::vector<double> e;
  for (int k = 1; k <= 11; k++) e.push_back(l.variable("e" + std::to_string(k)));
  return {l.gather("x", 3), l.gather("v", 3), l.gather("c_s", 4), e, l.time()};
}

// the tallies relative to the largest of them (an energy scale of the scene)
double max_diff(const State &a, const State &b)
{
  return std::max({max_rel_diff(a.x, b.x), max_rel_diff(a.v, b.v), max_rel_diff(a.s, b.s),
                   max_rel_diff(a.e, b.e), std::fabs(a.t - b.t) / a.t});
}

// the ranks of WORLD below n, as a communicator (MPI_COMM_NULL on the others)
MPI_Comm first_ranks(int n)
{
  int me;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  MPI_Comm c;
  MPI_Comm_split(MPI_COMM_WORLD, me < n ? 0 : MPI_UNDEFINED, me, &c);
  return c;
}

}    // namespace

// Run under "mpirun -np 4".  The porous pair over 400 steps (contact from step
// ~40: compaction, plastic flow, the bodies shear past each other; the sound
// speed halved after step 200, pair_style ssph sound_speed 0.5) on 1, 2 and
// 4 ranks: x, v, rho, rho0', S and every energy tally (among them the
// compaction and tensile work, whose trapezoid reads the pressure each atom
// carries across the exchanges, and the softening of the switch) agree to
// 1e-10 of their scales (round-off of the neighbour sums' order, amplified by
// the dynamics; a lost ghost update is 1e-3 and more).
TEST(MPI4, ResultsDoNotDependOnTheRankCount)
{
  int me, nprocs;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  MPI_Comm_size(MPI_COMM_WORLD, &nprocs);
  ASSERT_EQ(nprocs, 4) << "run this test with mpirun -np 4";
  if (me == 0) write_pair_data();
  MPI_Barrier(MPI_COMM_WORLD);
  State s[3];
  const int ranks[3] = {1, 2, 4};
  for (int k = 0; k < 3; k++) {
    MPI_Comm c = first_ranks(ranks[k]);
    if (c != MPI_COMM_NULL) {
      Lmp l(c);
      l.cmd(read_pair() + porous_styles() +
            "run 200 post no\npair_style ssph sound_speed 0.5\nrun 200 post no");
      s[k] = state_of(l);
      MPI_Comm_free(&c);
    }
    MPI_Barrier(MPI_COMM_WORLD);
  }
  double diff[2] = {0.0, 0.0};
  if (me == 0) {
    diff[0] = max_diff(s[0], s[1]);
    diff[1] = max_diff(s[0], s[2]);
    double r0 = 0.0;
    for (std::size_t i = 1; i < s[0].s.size(); i += 4) r0 = std::max(r0, s[0].s[i]);
    std::printf("porous pair, 400 steps: 1 vs 2 ranks %.3g, 1 vs 4 ranks %.3g (rho0' up to %.1f)\n", diff[0],
                diff[1], r0);
    EXPECT_GT(r0, 105.0);          // it did compact
    EXPECT_GT(s[0].e[10], 0.0);    // and the switch took elastic energy out
  }
  MPI_Bcast(diff, 2, MPI_DOUBLE, 0, MPI_COMM_WORLD);
  EXPECT_LT(diff[0], 1e-10);
  EXPECT_LT(diff[1], 1e-10);
}

// A restart file written on 2 ranks after 200 steps continues on 1 and on 4
// ranks to step 400 as the 2-rank run continued without a restart (to 1e-10:
// the decompositions' round-off as above; the restart itself is exact).
TEST(MPI4, RestartOnTwoRanksContinuesOnOneAndFour)
{
  int me;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  if (me == 0) write_pair_data();
  MPI_Barrier(MPI_COMM_WORLD);
  const std::string file = "ssph_test_mpi4.restart";
  State ref, s1, s4;
  {
    MPI_Comm c = first_ranks(2);
    if (c != MPI_COMM_NULL) {
      Lmp l(c);
      l.cmd(read_pair() + porous_styles() + "run 200 post no\nwrite_restart " + file + "\nrun 200 post no");
      ref = state_of(l);
      MPI_Comm_free(&c);
    }
    MPI_Barrier(MPI_COMM_WORLD);
  }
  const std::string cont = "processors * 1 1\nread_restart " + file + "\n" + porous_styles() + "run 200 post no";
  if (me == 0) {
    Lmp l(MPI_COMM_SELF);
    l.cmd(cont);
    s1 = state_of(l);
  }
  MPI_Barrier(MPI_COMM_WORLD);
  {
    Lmp l(MPI_COMM_WORLD);
    l.cmd(cont);
    s4 = state_of(l);
  }
  double diff[2] = {0.0, 0.0};
  if (me == 0) {
    diff[0] = max_diff(ref, s1);
    diff[1] = max_diff(ref, s4);
    std::printf("restart written on 2 ranks, continued: on 1 rank %.3g, on 4 ranks %.3g from the 2-rank run\n",
                diff[0], diff[1]);
    std::remove(file.c_str());
    std::remove(PAIR_DATA.c_str());
  }
  MPI_Bcast(diff, 2, MPI_DOUBLE, 0, MPI_COMM_WORLD);
  EXPECT_LT(diff[0], 1e-10);
  EXPECT_LT(diff[1], 1e-10);
}

namespace {

// the pair of brittle ice (ice_brittle: ice_elastic with fracture weibull),
// which cracks throughout as the bodies meet and part
std::string brittle_styles(const char *material)
{
  char buf[1024];
  std::snprintf(buf, sizeof(buf),
                "pair_style ssph\npair_coeff * * %s/elastic.ssph %s %s h %.17g\n"
                "neighbor 0.03 bin\nneigh_modify every 1 delay 0 check yes\n"
                "fix state all ssph\ntimestep 2e-4\n"
                "compute s all ssph/atom damage nactive nflaws wfracture\n",
                SSPH_POTENTIALS, material, material, 1.3 * 0.16 / std::sqrt(2.0));
  return buf;
}

struct Damage {
  std::vector<double> x, s;
};
Damage damage_of(Lmp &l)
{
  return {l.gather("x", 3), l.gather("c_s", 4)};
}

// The damage of a brittle pair (material) after 55 + `more` steps on 1 rank
// in one run, on 2 and 4 ranks in two (the 2-rank run writing a restart
// file between them), and continued from that file on 1 and 4: the largest
// relative differences of x and the damage columns from the 1-rank run (vs
// 2, vs 4, restart on 1, on 4), the atoms whose flaw counts differ, the mean D.
std::vector<double> fracture_runs(const char *material, int more)
{
  const std::string second = "run " + std::to_string(more) + " post no";
  int me;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  if (me == 0) write_pair_data();
  MPI_Barrier(MPI_COMM_WORLD);
  const std::string file = "ssph_test_mpi4_fracture.restart";
  Damage d[3], r1, r4;
  const int ranks[3] = {1, 2, 4};
  for (int k = 0; k < 3; k++) {
    MPI_Comm c = first_ranks(ranks[k]);
    if (c != MPI_COMM_NULL) {
      Lmp l(c);
      l.cmd(read_pair() + brittle_styles(material) +
            (ranks[k] == 1 ? "run " + std::to_string(55 + more) + " post no"
                           : "run 55 post no\n" + (ranks[k] == 2 ? "write_restart " + file + "\n" : std::string()) +
                     second));
      d[k] = damage_of(l);
      MPI_Comm_free(&c);
    }
    MPI_Barrier(MPI_COMM_WORLD);
  }
  const std::string cont =
      "processors * 1 1\nread_restart " + file + "\n" + brittle_styles(material) + second;
  if (me == 0) {
    Lmp l(MPI_COMM_SELF);
    l.cmd(cont);
    r1 = damage_of(l);
  }
  MPI_Barrier(MPI_COMM_WORLD);
  {
    Lmp l(MPI_COMM_WORLD);
    l.cmd(cont);
    r4 = damage_of(l);
  }
  std::vector<double> diff(6, 0.0);
  if (me == 0) {
    const Damage *other[4] = {&d[1], &d[2], &r1, &r4};
    const std::size_t n = d[0].s.size() / 4;
    for (std::size_t i = 0; i < n; i++) diff[5] += d[0].s[4 * i] / n;
    for (int k = 0; k < 4; k++) {
      diff[k] = std::max(max_rel_diff(d[0].x, other[k]->x), max_rel_diff(d[0].s, other[k]->s));
      for (std::size_t i = 0; i < n; i++)
        if (d[0].s[4 * i + 2] != other[k]->s[4 * i + 2]) diff[4] += 1.0;    // flaw counts differ
    }
    std::printf("%s pair, %d steps, mean D %.3f: 1 vs 2 ranks %.3g, vs 4 ranks %.3g; restart on 2 ranks "
                "continued on 1 %.3g, on 4 %.3g; flaw counts differing %g\n",
                material, 55 + more, diff[5], diff[0], diff[1], diff[2], diff[3], diff[4]);
    std::remove(file.c_str());
    std::remove(PAIR_DATA.c_str());
  }
  MPI_Bcast(diff.data(), 6, MPI_DOUBLE, 0, MPI_COMM_WORLD);
  return diff;
}

}    // namespace

// Run under "mpirun -np 4".  Damage does not depend on the ranks or on a
// restart: the brittle pair over 110 steps (contact from step ~40, cracking
// from step ~45; mean D 0.74 at the end, 0.026 at step 90 and 0.95 at 140) on
// 1 rank in one run, on 2 and 4 ranks in two, and continued on 1 and 4 ranks
// from a restart the 2-rank run wrote at step 55.  Each
// particle's flaws come from its ID and the seed: its flaw count is the same
// number on every run; D, the active flaws and the released energy agree to
// 1e-10 of their scales (the round-off of the neighbour sums, amplified; an
// activation moved by round-off moves D by as little, since a flaw activates
// where the strain crosses its threshold within the step), and so do x.
// The same with the non-local strain (ice_brittle_nonlocal, radius 0.45 m
// beyond the pair's reach of 0.32 m), over 103 steps (mean D 0.61): its ghosts are fix
// ssph's, and a run's set-up keeps the strain's rate (a second run, or one
// from a restart, continues the first).  Planted: the ghosts' values not
// sent (fix ssph's forward communication left out), 2 and 4 ranks differ
// from 1 by 0.92 and 1.3.
TEST(MPI4, FractureDoesNotDependOnTheRanksOrARestart)
{
  const auto d = fracture_runs("ice_brittle", 55);
  EXPECT_GT(d[5], 0.1);    // it cracked, partly
  EXPECT_LT(d[5], 0.9);
  for (int k = 0; k < 4; k++) EXPECT_LT(d[k], 1e-10);
  EXPECT_EQ(d[4], 0.0);
  // the non-local strain (it cracks later and then faster than the local one)
  const auto nl = fracture_runs("ice_brittle_nonlocal", 48);
  EXPECT_GT(nl[5], 0.1);
  EXPECT_LT(nl[5], 0.9);
  for (int k = 0; k < 4; k++) EXPECT_LT(nl[k], 1e-10);
  EXPECT_EQ(nl[4], 0.0);
}

// Run under "mpirun -np 4".  The free-face patch test of
// Elastic.UniformStressAtFreeFaces on 1, 2 and 4 ranks (the slab's atoms and
// ghosts across the periodic x and z and the sub-domains): off and rates pass
// all three states, consistent and angular the two without pressure, to
// round-off on every decomposition (bound 1e-10 of s dx^2, as on one rank);
// the uniaxial residual of consistent and angular is the same on all.
TEST(MPI4, UniformStressAtFreeFacesOnEveryDecomposition)
{
  int me;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  const int ranks[3] = {1, 2, 4};
  double residual[3] = {0, 0, 0};
  for (int k = 0; k < 3; k++) {
    MPI_Comm c = first_ranks(ranks[k]);
    if (c != MPI_COMM_NULL) {
      for (const char *mode : {"off", "rates", "consistent", "angular"})
        for (const char *lattice : {"sc", "fcc"})
          for (int state = 0; state < 3; state++) {
            const double r = ssph_test::slab_force(mode, lattice, state, 0.0, c);
            const bool whole = std::string(mode) == "off" || std::string(mode) == "rates";
            if (whole || state > 0) EXPECT_LT(r, 1e-10) << mode << " " << lattice << " " << state << " on " << ranks[k];
            if (std::string(mode) == "angular" && state == 0 && std::string(lattice) == "sc") residual[k] = r;
          }
      MPI_Comm_free(&c);
    }
    MPI_Barrier(MPI_COMM_WORLD);
  }
  if (me == 0) {
    std::printf("uniaxial residual of angular (sc) on 1, 2, 4 ranks: %.15g %.15g %.15g\n", residual[0], residual[1],
                residual[2]);
    EXPECT_NEAR(residual[1], residual[0], 1e-12);
    EXPECT_NEAR(residual[2], residual[0], 1e-12);
  }
}

// Run under "mpirun -np 8" (oversubscribed here; a cluster node has more cores): the porous
// pair of MPI4.ResultsDoNotDependOnTheRankCount on 1 rank and on 8 ranks with the tiled
// decomposition, balanced by recursive bisection at the start and every 50 steps (fix
// balance: the atoms, with fix ssph's per-atom state, migrate between the ranks as the bodies
// compact): the same state and energy tallies to 1e-10 of their scales.
TEST(MPI8, TiledAndRebalancedAsOneRank)
{
  int me, nprocs;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  MPI_Comm_size(MPI_COMM_WORLD, &nprocs);
  ASSERT_EQ(nprocs, 8) << "run this test with mpirun -np 8";
  if (me == 0) write_pair_data();
  MPI_Barrier(MPI_COMM_WORLD);
  const std::string steps = "run 200 post no\npair_style ssph sound_speed 0.5\nrun 200 post no";
  State one, eight;
  MPI_Comm c = first_ranks(1);
  if (c != MPI_COMM_NULL) {
    Lmp l(c);
    l.cmd(read_pair() + porous_styles() + steps);
    one = state_of(l);
    MPI_Comm_free(&c);
  }
  MPI_Barrier(MPI_COMM_WORLD);
  double imbalance = 0.0;
  {
    Lmp l;
    l.cmd("comm_style tiled\n" + read_pair() + porous_styles() +
          "balance 1.0 rcb\nfix balance all balance 50 1.05 rcb\nvariable imb equal f_balance\n" + steps);
    eight = state_of(l);
    imbalance = l.variable("imb");
  }
  double diff = 0.0;
  if (me == 0) {
    diff = max_diff(one, eight);
    std::printf("porous pair, 400 steps: 1 rank vs 8 ranks tiled and rebalanced %.3g (imbalance %.3f)\n", diff,
                imbalance);
  }
  MPI_Bcast(&diff, 1, MPI_DOUBLE, 0, MPI_COMM_WORLD);
  EXPECT_LT(diff, 1e-10);
  EXPECT_GE(imbalance, 1.0);    // (fix balance's value: the imbalance after its last balancing)
}

namespace {

// the pair of ice_elastic_tillotson (Tillotson's EOS of the internal energy)
// with the standard viscosity: the atoms' e holds the stress work and the heat
std::string energy_styles()
{
  char buf[1024];
  std::snprintf(buf, sizeof(buf),
                "pair_style ssph viscosity standard\npair_coeff * * %s/elastic.ssph ice_elastic_tillotson "
                "ice_elastic_tillotson h %.17g\n"
                "neighbor 0.03 bin\nneigh_modify every 1 delay 0 check yes\n"
                "fix state all ssph\ntimestep 2e-4\ncompute s all ssph/atom eint pressure\n"
                "variable heat equal f_state[1]\nvariable total equal f_state[10]\n",
                SSPH_POTENTIALS, 1.3 * 0.16 / std::sqrt(2.0));
  return buf;
}

}    // namespace

// Run under "mpirun -np 4".  The internal energy does not depend on the
// ranks or on a restart: the Tillotson pair over 160 steps (contact from step
// ~40) on 1 rank in one run, on 2 and 4 ranks in two, and continued on 1 and
// 4 ranks from a restart the 2-rank run wrote at step 80 (e and the heat the
// atoms are owed travel with them and are in the file; a pair's heat with a
// ghost atom reaches its owner by the reverse communication): e, p and x
// agree to 1e-10 of their scales, the ledger's heat (what the atoms are
// still owed) to 1e-10 of the impact energy.  Planted: the heat shares of the
// ghosts not sent (the pair's reverse communication of the heat column left
// out), 2 and 4 ranks differ from 1 by 3.6e-2 of e (largest e 772 J/kg), the heat owed
// by 4.9e-2 of the total.  Measured: 5e-15 and below.
TEST(MPI4, InternalEnergyDoesNotDependOnTheRanksOrARestart)
{
  int me;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  if (me == 0) write_pair_data();
  MPI_Barrier(MPI_COMM_WORLD);
  const std::string file = "ssph_test_mpi4_energy.restart";
  struct State {
    std::vector<double> x, s;
    double heat = 0.0, total = 0.0;
  };
  auto state_of = [](Lmp &l) { return State{l.gather("x", 3), l.gather("c_s", 2), l.variable("heat"), l.variable("total")}; };
  State d[3], r1, r4;
  const int ranks[3] = {1, 2, 4};
  for (int k = 0; k < 3; k++) {
    MPI_Comm c = first_ranks(ranks[k]);
    if (c != MPI_COMM_NULL) {
      Lmp l(c);
      l.cmd(read_pair() + energy_styles() +
            (ranks[k] == 1 ? "run 160 post no"
                           : "run 80 post no\n" + (ranks[k] == 2 ? "write_restart " + file + "\n" : std::string()) +
                     "run 80 post no"));
      d[k] = state_of(l);
      MPI_Comm_free(&c);
    }
    MPI_Barrier(MPI_COMM_WORLD);
  }
  const std::string cont = "processors * 1 1\nread_restart " + file + "\n" + energy_styles() + "run 80 post no";
  if (me == 0) {
    Lmp l(MPI_COMM_SELF);
    l.cmd(cont);
    r1 = state_of(l);
  }
  MPI_Barrier(MPI_COMM_WORLD);
  {
    Lmp l(MPI_COMM_WORLD);
    l.cmd(cont);
    r4 = state_of(l);
  }
  std::vector<double> diff(6, 0.0);
  if (me == 0) {
    const State *other[4] = {&d[1], &d[2], &r1, &r4};
    double emax = 0.0;
    for (std::size_t i = 0; i < d[0].s.size(); i += 2) emax = std::max(emax, d[0].s[i]);
    diff[5] = emax;
    for (int k = 0; k < 4; k++) {
      diff[k] = std::max(max_rel_diff(d[0].x, other[k]->x), max_rel_diff(d[0].s, other[k]->s));
      diff[4] = std::max(diff[4], std::fabs(other[k]->heat - d[0].heat) / d[0].total);
    }
    std::printf("Tillotson pair, 160 steps, largest e %.4g J/kg: 1 vs 2 ranks %.3g, vs 4 ranks %.3g; restart on 2 "
                "ranks continued on 1 %.3g, on 4 %.3g; heat owed differing by %.3g of the total\n",
                diff[5], diff[0], diff[1], diff[2], diff[3], diff[4]);
    std::remove(file.c_str());
    std::remove(PAIR_DATA.c_str());
  }
  MPI_Bcast(diff.data(), 6, MPI_DOUBLE, 0, MPI_COMM_WORLD);
  EXPECT_GT(diff[5], 10.0);    // the pair heated
  for (int k = 0; k < 4; k++) EXPECT_LT(diff[k], 1e-10);
  EXPECT_LT(diff[4], 1e-10);
}
