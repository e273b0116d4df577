// Golden regression tests, in the manner of LAMMPS's unittest/force-styles:
// small scenes run for a few tens of steps, their per-atom state (x, v, f,
// density, stress, EOS history, plastic factor and work) and global tallies
// compared with reference files in unittest/golden/ at about 1e-12 relative.
//
// Each scene runs with newton on and off, straight through and as a
// write_restart / read_restart in the middle, on the ranks of the calling
// communicator (1 in test_lammps, 2 in test_mpi).
//
// Regenerating the references (only on purpose; the commit says why):
//   bash scripts/regenerate_golden.sh
// (runs test_lammps with SSPH_GOLDEN_WRITE=1: the 1-rank, newton on, straight
// run of each scene writes its file).  A new scene alone:
//   SSPH_GOLDEN_WRITE=1 build/unittest/test_lammps \
//     --gtest_filter='Scenes/Golden.*/<scene>_newton_on'

#pragma once

#include "ssph_lammps.h"

#include <mpi.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace ssph_golden {

struct Scene {
  std::string name;
  std::string atoms;     // box, atoms, velocities (before the styles; not repeated after read_restart)
  std::string styles;    // pair style, fixes (repeated after read_restart)
  std::string columns;   // compute ssph/atom quantities recorded per atom
  std::vector<std::string> globals;    // equal-style expressions recorded
  int nsteps;
};

inline std::string fmt(const char *f, double a)
{
  char buf[64];
  std::snprintf(buf, sizeof(buf), f, a);
  return buf;
}

// The scenes.  Sizes (300-700 particles) and lengths (30-40 steps) keep the
// runs under a second each, and short enough that the round-off of a
// different summation order (newton, ranks, re-sorting on restart) stays far
// below the tolerance: it grows with the dynamics' amplification, measured
// in the tests' output.
inline std::vector<Scene> scenes()
{
  std::vector<Scene> s;
  const std::string elastic = SSPH_POTENTIALS "/elastic.ssph";
  const std::string ice = SSPH_POTENTIALS "/ice.ssph";
  const std::string rubber = SSPH_POTENTIALS "/rubber.ssph";

  // two spheres of radius R on an fcc lattice of constant a, one lattice
  // constant apart along x (in contact), the second offset by `offset` (y z)
  // and the two moving at +-(vx, vy); `mass` sets rho0 = 100 per site
  auto touching = [](double a, double R, const std::string &box, const std::string &style,
                     const std::string &mass, const std::string &offset, double vx, double vy) {
    return "units si\nboundary s s s\natom_style " + style + "\natom_modify map array\n"
           "lattice fcc " + fmt("%g", a) + "\nregion box block " + box + " units box\n"
           "create_box 2 box\n"
           "region s1 sphere " + fmt("%.17g", -R - 0.5 * a) + " 0 0 " + fmt("%g", R) + " units box\n"
           "region s2 sphere " + fmt("%.17g", R + 0.5 * a) + " " + offset + " " + fmt("%g", R) + " units box\n"
           "create_atoms 1 region s1\ncreate_atoms 2 region s2\n" +
           mass + " " + fmt("%.17g", 100.0 * a * a * a / 4.0) + "\n"
           "group left type 1\ngroup right type 2\n"
           "velocity left set " + fmt("%g", vx) + " " + fmt("%g", vy) + " 0 units box\n"
           "velocity right set " + fmt("%g", -vx) + " " + fmt("%g", 0.0 - vy) + " 0 units box\n";
  };

  // Two elastic spheres already in contact (one lattice spacing apart),
  // oblique; per-atom masses (atom_style sphere); corrected rates (the
  // paper's default), no viscosity, adaptive step.
  {
    const double a = 0.16, R = 0.4;
    Scene c;
    c.name = "elastic_spheres";
    c.atoms = touching(a, R, "-1.5 1.5 -1 1 -1 1", "sphere", "set group all mass", "0.12 0.05", 15, 1);
    c.styles = "pair_style ssph correction rates viscosity off\n"
               "pair_coeff * * " + elastic + " ice_elastic ice_elastic h " + fmt("%.17g", 1.3 * a / std::sqrt(2.0)) + "\n"
               "neighbor 0.03 bin\nneigh_modify every 1 delay 0 check yes\n"
               "fix state all ssph\nfix dt all ssph/adjust_dt 0.3\n";
    c.columns = "rho pressure cs cl sxx syy szz sxy sxz syz energy corrected";
    c.globals = {"f_state[1]", "f_state[2]"};
    c.nsteps = 40;
    s.push_back(c);
  }

  // The paper's porous ice (Sirono EOS), two spheres in contact at 2 x 25 m/s,
  // oblique: compaction and von Mises plasticity from the first steps.  Two
  // forms of the return, each with its correction and viscosity mode.  (No "energy" column: the compression energy of the
  // many nearly unstrained particles, ~K eps^2/2, carries the round-off of
  // eps relative 1/eps larger: 1e-11 where x, v, rho and S agree to 1e-13.)
  auto porous = [&](const std::string &name, const std::string &form, const std::string &pair) {
    const double a = 0.2, R = 0.55;
    Scene c;
    c.name = name;
    c.atoms = touching(a, R, "-2 2 -1.5 1.5 -1.5 1.5", "atomic", "mass *", "0.3 0", 25, 0);
    c.styles = "pair_style ssph " + pair + "\n"
               "pair_coeff * * " + ice + " ice ice h " + fmt("%.17g", 1.3 * a / std::sqrt(2.0)) + "\n"
               "neighbor 0.04 bin\nneigh_modify every 1 delay 0 check yes\n"
               "fix state all ssph\nfix yield all ssph/vonmises form " + form + "\n"
               "fix dt all ssph/adjust_dt 0.3\n";
    c.columns = "rho pressure cs cl sxx syy szz sxy sxz syz rho0p branch vmfactor wplastic";
    c.globals = {"f_state[1]", "f_state[2]"};
    c.nsteps = 40;
    s.push_back(c);
  };
  porous("porous_benz", "benz", "correction consistent viscosity switched");
  porous("porous_radial", "radial", "correction off viscosity standard");

  // A spinning, shearing ball of the non-porous elastic-plastic ice: the
  // torque-free correction (correction angular) with the radial return, the
  // switched viscosity and the artificial stress (its torque-free form); the
  // ball spans the sub-domain boundary at x = 0.
  {
    const double a = 0.16, R = 0.45;
    Scene c;
    c.name = "plastic_ball_angular";
    c.atoms = "units si\nboundary s s s\natom_style atomic\natom_modify map array\n"
              "lattice fcc " + fmt("%g", a) + "\nregion box block -1 1 -1 1 -1 1 units box\ncreate_box 1 box\n"
              "region ball sphere 0.013 0.007 0 " + fmt("%g", R) + " units box\n"
              // each half on one rank of 2 (sub-domains split at x = 0): the same atom IDs as on 1
              "region left block INF -0.04 INF INF INF INF units box\n"
              "region right block -0.04 INF INF INF INF INF units box\n"
              "region b1 intersect 2 ball left\nregion b2 intersect 2 ball right\n"
              "create_atoms 1 region b1\ncreate_atoms 1 region b2\n"
              "mass 1 " + fmt("%.17g", 100.0 * a * a * a / 4.0) + "\n"
              "variable vx atom -10.0*y+8.0*z\nvariable vy atom 10.0*x\nvariable vz atom 4.0*x\n"
              "velocity all set v_vx v_vy v_vz\n";
    c.styles = "pair_style ssph correction angular viscosity switched artificial_stress 0.3 4 " +
               fmt("%.17g", a / std::sqrt(2.0)) + "\n"
               "pair_coeff * * " + ice + " ice_plastic h " + fmt("%.17g", 1.3 * a / std::sqrt(2.0)) + "\n"
               "neighbor 0.03 bin\nneigh_modify every 1 delay 0 check yes\n"
               "fix state all ssph\nfix yield all ssph/vonmises form radial\nfix dt all ssph/adjust_dt 0.3\n";
    c.columns = "rho pressure cs cl sxx syy szz sxy sxz syz vmfactor wplastic corrected rxx ryy rxy";
    c.globals = {"f_state[1]", "f_state[2]", "f_yield"};
    c.nsteps = 40;
    s.push_back(c);
  }

  // The 2D rubber rings (Swegle 1992; Gray et al. 2001) at coarse spacing,
  // touching: artificial stress (Monaghan 2000) with the standard viscosity,
  // corrected rates, a fixed step.
  {
    const double dx = 0.25;
    Scene c;
    c.name = "rings_2d";
    c.atoms = "units lj\ndimension 2\nboundary s s p\natom_style atomic\natom_modify map array\n"
              "lattice sq " + fmt("%.17g", 1.0 / (dx * dx)) + "\n"
              "region box block -10 10 -6 6 -0.5 0.5 units box\ncreate_box 2 box\n"
              "region o1 cylinder z " + fmt("%.17g", -4.0 - 0.5 * dx) + " 0 4 INF INF units box\n"
              "region i1 cylinder z " + fmt("%.17g", -4.0 - 0.5 * dx) + " 0 3 INF INF units box side out\n"
              "region r1 intersect 2 o1 i1\n"
              "region o2 cylinder z " + fmt("%.17g", 4.0 + 0.5 * dx) + " 0.5 4 INF INF units box\n"
              "region i2 cylinder z " + fmt("%.17g", 4.0 + 0.5 * dx) + " 0.5 3 INF INF units box side out\n"
              "region r2 intersect 2 o2 i2\n"
              "create_atoms 1 region r1\ncreate_atoms 2 region r2\n"
              "mass * " + fmt("%.17g", dx * dx) + "\n"
              "group left type 1\ngroup right type 2\n"
              "velocity left set 0.2 0 0 units box\nvelocity right set -0.2 0 0 units box\n";
    c.styles = "pair_style ssph correction rates viscosity standard artificial_stress 0.3 4 " + fmt("%.17g", dx) + "\n"
               "pair_coeff * * " + rubber + " rubber rubber h " + fmt("%.17g", 1.3 * dx) + "\n"
               "neighbor " + fmt("%.17g", 0.3 * dx) + " bin\nneigh_modify every 1 delay 0 check yes\n"
               "fix state all ssph\nfix 2d all enforce2d\ntimestep 0.05\n";
    c.columns = "rho pressure sxx syy szz sxy sxz syz energy rxx ryy rxy";
    c.globals = {"f_state[1]", "f_state[2]"};
    c.nsteps = 40;
    s.push_back(c);
  }
  return s;
}

// What a run records: named global values, then per-atom columns by atom ID.
struct Record {
  std::vector<std::string> gnames;
  std::vector<double> global;
  std::vector<std::string> cnames;
  std::vector<double> atoms;    // natoms x cnames.size(), row-major, by atom ID
};

inline std::vector<std::string> words(const std::string &text)
{
  std::vector<std::string> w;
  std::istringstream in(text);
  std::string s;
  while (in >> s) w.push_back(s);
  return w;
}

inline Record record(ssph_test::Lmp &l, const Scene &sc)
{
  Record r;
  std::vector<std::string> g = {"time", "dt", "ke"};
  g.insert(g.end(), sc.globals.begin(), sc.globals.end());
  for (std::size_t k = 0; k < g.size(); k++) {
    l.cmd("variable golden_g" + std::to_string(k) + " equal " + g[k]);
    r.gnames.push_back(g[k]);
    r.global.push_back(l.variable("golden_g" + std::to_string(k)));
  }
  const auto q = words(sc.columns);
  const auto x = l.gather("x", 3), v = l.gather("v", 3), f = l.gather("f", 3);
  const auto c = l.gather("c_golden", q.size());
  r.cnames = {"x", "y", "z", "vx", "vy", "vz", "fx", "fy", "fz"};
  r.cnames.insert(r.cnames.end(), q.begin(), q.end());
  const std::size_t n = x.size() / 3, nc = r.cnames.size();
  r.atoms.resize(n * nc);
  for (std::size_t i = 0; i < n; i++) {
    for (int k = 0; k < 3; k++) {
      r.atoms[i * nc + k] = x[3 * i + k];
      r.atoms[i * nc + 3 + k] = v[3 * i + k];
      r.atoms[i * nc + 6 + k] = f[3 * i + k];
    }
    for (std::size_t k = 0; k < q.size(); k++) r.atoms[i * nc + 9 + k] = c[q.size() * i + k];
  }
  return r;
}

// Runs the scene on `comm`: straight through, or half, write_restart, a new
// instance that reads it and redefines the styles, and the other half.
// threads > 1: pair ssph with that many OpenMP threads (package omp)
inline Record run(const Scene &sc, bool newton, bool restart, MPI_Comm comm, int threads = 1)
{
  const std::string nw = std::string("newton ") + (newton ? "on" : "off") + "\n";
  const std::string styles = sc.styles + "compute golden all ssph/atom " + sc.columns + "\n";
  const std::string pre = "processors * 1 1\n" + nw + (threads > 1 ? "package omp " + std::to_string(threads) + "\n" : "");
  if (!restart) {
    ssph_test::Lmp l(comm);
    l.cmd(pre + sc.atoms + styles + "run " + std::to_string(sc.nsteps) + " post no");
    return record(l, sc);
  }
  int np = 1;
  MPI_Comm_size(comm, &np);
  const std::string file = "ssph_golden_" + sc.name + (newton ? "_on_" : "_off_") + std::to_string(np) + ".restart";
  const int n1 = sc.nsteps / 2;
  {
    ssph_test::Lmp l(comm);
    l.cmd(pre + sc.atoms + styles + "run " + std::to_string(n1) + " post no\nwrite_restart " + file);
  }
  ssph_test::Lmp l(comm);
  l.cmd("processors * 1 1\nread_restart " + file + "\n" + nw + styles + "run " +
        std::to_string(sc.nsteps - n1) + " post no");
  Record r = record(l, sc);
  int me = 0;
  MPI_Comm_rank(comm, &me);
  MPI_Barrier(comm);
  if (me == 0) std::remove(file.c_str());
  return r;
}

inline std::string ref_path(const Scene &sc)
{
  return std::string(SSPH_GOLDEN_DIR) + "/" + sc.name + ".ref";
}

inline void write_ref(const Scene &sc, const Record &r)
{
  std::ofstream out(ref_path(sc));
  out << "# golden reference of scene " << sc.name << ": " << sc.nsteps
      << " steps, 1 rank, newton on (unittest/golden/golden.h; regenerate with "
         "scripts/regenerate_golden.sh)\n";
  char buf[64];
  for (std::size_t k = 0; k < r.gnames.size(); k++) {
    std::snprintf(buf, sizeof(buf), "%.17g", r.global[k]);
    out << "global " << r.gnames[k] << " " << buf << "\n";
  }
  out << "columns";
  for (const auto &c : r.cnames) out << " " << c;
  out << "\n";
  const std::size_t nc = r.cnames.size();
  for (std::size_t i = 0; i < r.atoms.size() / nc; i++) {
    for (std::size_t k = 0; k < nc; k++) {
      std::snprintf(buf, sizeof(buf), "%.17g", r.atoms[i * nc + k]);
      out << (k ? " " : "") << buf;
    }
    out << "\n";
  }
}

inline Record read_ref(const Scene &sc)
{
  std::ifstream in(ref_path(sc));
  if (!in) throw std::runtime_error("no reference file " + ref_path(sc) + " (scripts/regenerate_golden.sh)");
  Record r;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    const auto w = words(line);
    if (w[0] == "global") {
      r.gnames.push_back(w[1]);
      r.global.push_back(std::stod(w[2]));
    } else if (w[0] == "columns") {
      r.cnames.assign(w.begin() + 1, w.end());
    } else {
      for (const auto &s : w) r.atoms.push_back(std::stod(s));
    }
  }
  return r;
}

// Worst difference of a record against the reference: per column (and per
// global value), |a - b| / max |reference column|; a column that is zero in
// the reference must be zero.  Returns the worst value and names its place.
inline double compare(const Record &ref, const Record &r, std::string &where)
{
  where = "";
  if (ref.cnames != r.cnames || ref.atoms.size() != r.atoms.size() || ref.gnames != r.gnames) {
    where = "layout (columns, atom count or globals) differs from the reference";
    return INFINITY;
  }
  double worst = 0.0;
  auto note = [&](double d, const std::string &w) {
    if (!(d <= worst)) {    // also catches NaN
      worst = std::isnan(d) ? INFINITY : d;
      where = w;
    }
  };
  for (std::size_t k = 0; k < ref.global.size(); k++) {
    const double s = std::fabs(ref.global[k]);
    const double d = std::fabs(r.global[k] - ref.global[k]);
    note(s > 0.0 ? d / s : (d > 0.0 ? INFINITY : 0.0), "global " + ref.gnames[k]);
  }
  const std::size_t nc = ref.cnames.size(), n = ref.atoms.size() / nc;
  for (std::size_t k = 0; k < nc; k++) {
    double s = 0.0, d = 0.0;
    std::size_t at = 0;
    for (std::size_t i = 0; i < n; i++) {
      s = std::max(s, std::fabs(ref.atoms[i * nc + k]));
      const double di = std::fabs(r.atoms[i * nc + k] - ref.atoms[i * nc + k]);
      if (!(di <= d)) {
        d = di;
        at = i;
      }
    }
    note(s > 0.0 ? d / s : (d > 0.0 ? INFINITY : 0.0),
         "column " + ref.cnames[k] + " of atom ID " + std::to_string(at + 1));
  }
  return worst;
}

inline bool regenerating()
{
  const char *w = std::getenv("SSPH_GOLDEN_WRITE");
  return w && std::string(w) == "1";
}

}    // namespace ssph_golden
