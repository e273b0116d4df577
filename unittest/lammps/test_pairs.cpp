// The gathers of the pair passes (src/ssph_pairs.h) against the scalar loop
// they stand for: the neighbours inside the support in the list's order, with
// the same x_i - x_j and r^2 bit for bit.  Compiled as the plugin is (its
// -march), so that the vector path the plugin runs is the one tested.
#include "comm.h"
#include "compute_ssph_gradient.h"
#include "fix_ssph.h"
#include "force.h"
#include "modify.h"
#include "neigh_list.h"
#include "pair.h"
#include "ssph_lammps.h"
#include "ssph_pairs.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

namespace {

using LAMMPS_NS::NeighList;
using LAMMPS_NS::SSPHPairs;

// A list of n atoms whose entries hold random neighbours (some with LAMMPS's
// special-bond bits set) and counts 0 .. 37: every tail length of the blocks of 8.
struct Scene {
  int n = 60;
  std::vector<int> type, ilist, numneigh, entries;
  std::vector<int *> firstneigh;
  std::vector<double> pos8, pos3;    // positions at stride 8 (a record) and 3 (LAMMPS's x)
  double cut[3] = {0.0, 0.09, 0.25};    // squared cutoffs of the pairs of one type with types 1, 2

  explicit Scene(unsigned seed)
  {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-0.4, 0.4);
    type.resize(n);
    pos8.assign(8 * n, -7.0);
    pos3.resize(3 * n);
    for (int i = 0; i < n; i++) {
      type[i] = 1 + (int) (rng() % 2);
      for (int k = 0; k < 3; k++) {
        pos8[8 * i + k] = u(rng);
        pos3[3 * i + k] = pos8[8 * i + k] + 0.05 * u(rng);
      }
    }
    for (int i = 0; i < n; i++) {
      ilist.push_back(i);
      numneigh.push_back(i % 38);
      for (int m = 0; m < i % 38; m++) {
        int j = (int) (rng() % n);
        if (rng() % 5 == 0) j |= (int) ((rng() % 3 + 1) << SBBITS);
        entries.push_back(j);
      }
    }
    int at = 0;
    for (int i = 0; i < n; i++) {
      firstneigh.push_back(entries.data() + at);
      at += numneigh[i];
    }
  }
  // a LAMMPS list over the arrays (not owning them)
  void fill(NeighList &list)
  {
    list.copymode = 1;
    list.inum = n;
    list.ilist = ilist.data();
    list.numneigh = numneigh.data();
    list.firstneigh = firstneigh.data();
  }
};

// what the gathers stand for: the scalar loop over the list
struct Expected {
  std::vector<int> j, jtype;
  std::vector<double> dx, dy, dz, rsq;
};
Expected scalar(const Scene &s, int i, const double *xi, const double *pos, int stride, bool uniform)
{
  Expected e;
  const double c0 = s.cut[s.type[i]];
  for (int m = 0; m < s.numneigh[i]; m++) {
    const int j = s.firstneigh[i][m] & NEIGHMASK;
    const double *xj = pos + stride * j;
    const double dx = xi[0] - xj[0], dy = xi[1] - xj[1], dz = xi[2] - xj[2];
    const double rr = dx * dx + dy * dy + dz * dz;
    if (!(rr < (uniform ? c0 : s.cut[s.type[j]]))) continue;
    e.j.push_back(j);
    e.jtype.push_back(s.type[j]);
    e.dx.push_back(dx);
    e.dy.push_back(dy);
    e.dz.push_back(dz);
    e.rsq.push_back(rr);
  }
  return e;
}

// n pairs of p against e, bit for bit
void same(const SSPHPairs &p, int n, const Expected &e, const char *what, int i)
{
  ASSERT_EQ(n, (int) e.j.size()) << what << " atom " << i;
  for (int m = 0; m < n; m++) {
    EXPECT_EQ(p.j[m], e.j[m]) << what << " atom " << i << " pair " << m;
    EXPECT_EQ(p.jtype[m], e.jtype[m]) << what << " atom " << i << " pair " << m;
    EXPECT_EQ(p.dx[m], e.dx[m]) << what << " atom " << i << " pair " << m;
    EXPECT_EQ(p.dy[m], e.dy[m]) << what << " atom " << i << " pair " << m;
    EXPECT_EQ(p.dz[m], e.dz[m]) << what << " atom " << i << " pair " << m;
    EXPECT_EQ(p.rsq[m], e.rsq[m]) << what << " atom " << i << " pair " << m;
  }
}

}    // namespace

TEST(Pairs, GathersMatchTheScalarLoop)
{
  ssph_test::Lmp l;
  for (unsigned seed : {1u, 2u, 3u}) {
    Scene s(seed);
    NeighList list(l.lmp);
    s.fill(list);
    std::vector<SSPHPairs> pairs;
    std::vector<int> share;
    LAMMPS_NS::fit_pairs(pairs, 2, &list, 1, share);
    int inside = 0, outside = 0;
    for (bool uniform : {true, false}) {
      for (int i = 0; i < s.n; i++) {
        const double *cut = &s.cut[0];
        const double *x8 = &s.pos8[8 * i], *x3 = &s.pos3[3 * i];
        const Expected e8 = scalar(s, i, x8, s.pos8.data(), 8, uniform);
        const Expected e3 = scalar(s, i, x3, s.pos3.data(), 3, uniform);
        inside += (int) e8.j.size();
        outside += s.numneigh[i] - (int) e8.j.size();
        const int n = pairs[0].gather<8>(&list, i, s.type.data(), cut, uniform, x8, s.pos8.data());
        same(pairs[0], n, e8, uniform ? "gather, uniform" : "gather, per type", i);
        int n1 = -1, n2 = -1;
        LAMMPS_NS::gather_pairs_twice<8, 3>(&list, i, s.type.data(), cut, uniform, x8, s.pos8.data(),
                                            pairs[0], n1, x3, s.pos3.data(), pairs[1], n2);
        same(pairs[0], n1, e8, "gather_pairs_twice, first", i);
        same(pairs[1], n2, e3, "gather_pairs_twice, second", i);
        // take: the second configuration's neighbours, known to be inside
        const std::vector<int> js(pairs[1].j.begin(), pairs[1].j.begin() + n2);
        pairs[0].take<3>(js.data(), n2, s.type.data(), x3, s.pos3.data());
        same(pairs[0], n2, e3, "take", i);
      }
    }
    // the scene tests both outcomes of the support test
    EXPECT_GT(inside, 200);
    EXPECT_GT(outside, 200);
  }
}

// correction angular: the force pass takes the neighbours the gradient pass of the same step
// found inside the support at x(n+1); a second force pass of that step tests the list itself.
// Both give the same forces bit for bit (two elastic spheres in contact, oblique, after 30
// steps: every kind of pair, stressed).
TEST(Pairs, ForcePassTakesTheGradientPassNeighbours)
{
  for (const char *newton : {"on", "off"}) {
    ssph_test::Lmp l;
    const double a = 0.25;
    char buf[1024];
    l.cmd(std::string("newton ") + newton);
    l.cmd(ssph_test::two_spheres(a, 0.5, 10, 1, 0.2, 0.1));
    std::snprintf(buf, sizeof(buf),
                  "pair_style ssph\n"
                  "pair_coeff * * %s ice_elastic ice_elastic h %.17g\n"
                  "neighbor 0.05 bin\nneigh_modify every 1 delay 0 check yes\n"
                  "fix state all ssph\ntimestep 5e-4\nrun 30 post no\n",
                  SSPH_POTENTIALS "/elastic.ssph", 1.3 * a / std::sqrt(2.0));
    l.cmd(buf);
    LAMMPS_NS::Atom *atom = l.lmp->atom;
    const int nlocal = atom->nlocal, nall = nlocal + atom->nghost;
    auto *fix = static_cast<LAMMPS_NS::FixSSPH *>(l.lmp->modify->get_fix_by_id("state"));
    // the force pass after a gradient pass of this step, then once more
    auto forces = [&]() {
      for (int i = 0; i < nall; i++)
        for (int k = 0; k < 3; k++) atom->f[i][k] = 0.0;
      l.lmp->force->pair->compute(0, 0);
      if (l.lmp->force->newton_pair) l.lmp->comm->reverse_comm();
      return std::vector<double>(&atom->f[0][0], &atom->f[0][0] + 3 * nlocal);
    };
    fix->gradient->compute_peratom();
    const std::vector<double> taken = forces(), tested = forces();
    double fmax = 0.0;
    for (double v : taken) fmax = std::max(fmax, std::fabs(v));
    ASSERT_GT(fmax, 0.0);
    int differ = 0;
    for (int k = 0; k < 3 * nlocal; k++) differ += taken[k] != tested[k];
    EXPECT_EQ(differ, 0) << "newton " << newton << ": of " << 3 * nlocal << " force components";
  }
}
