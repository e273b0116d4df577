// SPDX-License-Identifier: GPL-2.0-only
/* ----------------------------------------------------------------------
   SSPH plugin: pair ssph -- elastic-plastic solid SPH: the input, the model
   and the force pass (momentum equation with the full stress tensor,
   Monaghan artificial viscosity and artificial stress)
------------------------------------------------------------------------- */

#include "pair_ssph.h"
#include "ssph_cite.h"

#include "compute_ssph_gradient.h"
#include "fix_ssph.h"
#include "physics/artificial_stress.h"
#include "physics/viscosity.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "update.h"
#include "utils.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

using namespace LAMMPS_NS;

namespace {
// values per force record: x m w rho cs cl and F, padded to whole or half cache lines
constexpr int record_stride(int nf)
{
  return nf == 1 ? 12 : (nf == 6 ? 16 : 20);
}
}    // namespace

PairSSPH::PairSSPH(LAMMPS *lmp) :
    Pair(lmp), heat_power(0.0), art_power(0.0), model_ready(false), fix(nullptr), warned_courant(false), warned_slow(false),
    announced(false), dt_cfl(0.0), dt_cfl_tag(0), nmax(0), force_rec(nullptr), force_rec_art(nullptr),
    stride(20), comm_first(REC_RHO), comm_last(19), thread_f(lmp->memory, "pair:thread_f"),
    thread_vatom(lmp->memory, "pair:thread_vatom"), thread_fdiss(lmp->memory, "pair:thread_fdiss")
{
  ssph_cite::add(lmp, ssph_cite::method);
  ssph_cite::add(lmp, ssph_cite::solid);
  fdiss = nullptr;
  single_enable = 0;
  restartinfo = 0;
  one_coeff = 1;
  manybody_flag = 1;
  comm_forward = 0;    // set by init_style from the plan
  comm_reverse = 7;    // the dissipative forces of ghosts (newton on), and their heat (ndiss)
}

PairSSPH::~PairSSPH()
{
  memory->destroy(force_rec);
  memory->destroy(force_rec_art);
  memory->destroy(fdiss);
  if (allocated) {
    memory->destroy(setflag);
    memory->destroy(cutsq);
  }
}

void PairSSPH::allocate()
{
  allocated = 1;
  const int n = atom->ntypes + 1;
  memory->create(setflag, n, n, "pair:setflag");
  memory->create(cutsq, n, n, "pair:cutsq");
  for (int i = 0; i < n; i++)
    for (int j = 0; j < n; j++) setflag[i][j] = 0;
}

/* ----------------------------------------------------------------------
   pair_style ssph [correction off|rates|consistent|angular|whole] [correction_limit L]
                   [viscosity switched|standard|off]
                   [artificial_stress off | artificial_stress eps n dp]
                   [sound_speed F]
------------------------------------------------------------------------- */

void PairSSPH::settings(int narg, char **arg)
{
  ssph::Scheme &sc = input.scheme;
  sc = ssph::Scheme();    // the defaults decided in doc/schemes.md
  announced = false;
  int iarg = 0;
  while (iarg < narg) {
    const std::string key = arg[iarg];
    if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "pair_style ssph " + key, error);
    if (key == "correction") {
      if (!ssph::parse(arg[iarg + 1], sc.correction))
        error->all(FLERR, iarg + 1,
                   "Unknown pair style ssph correction mode {} (off, rates, consistent, angular, whole)",
                   arg[iarg + 1]);
    } else if (key == "correction_limit") {
      sc.correction_limit = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(sc.correction_limit > 1.0))
        error->all(FLERR, iarg + 1, "Pair style ssph correction_limit must be > 1");
    } else if (key == "viscosity") {
      if (!ssph::parse(arg[iarg + 1], sc.viscosity))
        error->all(FLERR, iarg + 1,
                   "Unknown pair style ssph viscosity mode {} (switched, standard, off)",
                   arg[iarg + 1]);
    } else if (key == "artificial_stress") {
      if (strcmp(arg[iarg + 1], "off") == 0) {
        sc.as_eps = 0.0;
      } else {
        if (iarg + 4 > narg)
          utils::missing_cmd_args(FLERR, "pair_style ssph artificial_stress", error);
        sc.as_eps = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
        sc.as_n = utils::inumeric(FLERR, arg[iarg + 2], false, lmp);
        sc.as_dp = utils::numeric(FLERR, arg[iarg + 3], false, lmp);
        if (!(sc.as_eps > 0.0))
          error->all(FLERR, iarg + 1,
                     "Pair style ssph artificial_stress eps must be > 0 (or use off)");
        if (sc.as_n < 1 || sc.as_n > 16)
          error->all(FLERR, iarg + 2,
                     "Pair style ssph artificial_stress exponent n must be in 1..16");
        if (!(sc.as_dp > 0.0))
          error->all(FLERR, iarg + 3, "Pair style ssph artificial_stress spacing dp must be > 0");
        iarg += 2;
      }
    } else if (key == "sound_speed") {
      sc.sound_speed = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(sc.sound_speed > 0.0 && sc.sound_speed <= 1.0))
        error->all(FLERR, iarg + 1, "Pair style ssph sound_speed must be in (0, 1], got {}",
                   arg[iarg + 1]);
    } else {
      error->all(FLERR, iarg,
                 "Unknown pair style ssph keyword {} (the keywords: correction, correction_limit, "
                 "viscosity, artificial_stress, sound_speed)",
                 key);
    }
    iarg += 2;
  }
}

/* ----------------------------------------------------------------------
   pair_coeff * * file mat_1 ... mat_N h h_1 [... h_N]
------------------------------------------------------------------------- */

void PairSSPH::coeff(int narg, char **arg)
{
  const int ntypes = atom->ntypes;
  if (!allocated) allocate();
  if (narg < 3 + ntypes + 2)
    error->all(FLERR,
               "Incorrect args for pair coefficients: expected "
               "'pair_coeff * * <file> <material per type ({})> h <h per type or one h>'",
               ntypes);
  // "* *" is enforced by LAMMPS for one_coeff styles

  // read the material file on rank 0 and broadcast its text; LAMMPS's
  // open_potential checks its UNITS: tag against the unit style in use
  matfile = arg[2];
  std::string text;
  if (comm->me == 0) {
    FILE *fp = utils::open_potential(matfile, lmp, nullptr);
    if (!fp)
      error->one(FLERR, "Cannot open SSPH material file {}: {}", matfile, utils::getsyserror());
    char buf[4096];
    size_t nread;
    while ((nread = fread(buf, 1, sizeof(buf), fp)) > 0) text.append(buf, nread);
    fclose(fp);
  }
  int len = text.size();
  MPI_Bcast(&len, 1, MPI_INT, 0, world);
  text.resize(len);
  MPI_Bcast(text.data(), len, MPI_CHAR, 0, world);

  ssph::MaterialFile file;
  try {
    file = ssph::parse_material_file(text);
  } catch (ssph::MaterialError &e) {
    error->all(FLERR, "SSPH material file {}: {}", matfile, e.what());
  }

  auto &specs = input.specs;
  auto &type2mat = input.type2mat;
  specs.clear();
  type2mat.assign(ntypes + 1, -1);
  std::vector<std::string> names;
  for (int i = 1; i <= ntypes; i++) {
    const std::string name = arg[2 + i];
    if (name == "NULL") continue;
    int m = 0;
    while (m < (int) names.size() && names[m] != name) m++;
    if (m == (int) names.size()) {
      auto it = file.materials.find(name);
      if (it == file.materials.end()) {
        std::string known;
        for (const auto &kv : file.materials) known += (known.empty() ? "" : ", ") + kv.first;
        error->all(FLERR, 2 + i, "Material {} not found in SSPH material file {} (it has: {})",
                   name, matfile, known);
      }
      try {
        const auto mat = ssph::make_material(it->second);    // (checked now, built at init)
        specs.push_back(it->second);
        for (const auto *law : {mat.eos_law, mat.strength_law})
          if (law && !law->reference.empty()) ssph_cite::add(lmp, law->reference.c_str());
      } catch (ssph::MaterialError &e) {
        error->all(FLERR, "SSPH material file {}: {}", matfile, e.what());
      }
      names.push_back(name);
    }
    type2mat[i] = m;
  }
  if (specs.empty()) error->all(FLERR, "Pair style ssph: all atom types are mapped to NULL");

  int iarg = 3 + ntypes;
  if (strcmp(arg[iarg], "h") != 0)
    error->all(FLERR, iarg, "Expected keyword h after the {} material names, got {}", ntypes,
               arg[iarg]);
  iarg++;
  const int nh = narg - iarg;
  if (nh != 1 && nh != ntypes)
    error->all(FLERR, iarg, "Keyword h needs 1 or {} smoothing lengths, got {}", ntypes, nh);
  auto &htype = input.h;
  htype.assign(ntypes + 1, 0.0);
  for (int i = 1; i <= ntypes; i++) {
    htype[i] = utils::numeric(FLERR, arg[iarg + (nh == 1 ? 0 : i - 1)], false, lmp);
    if (!(htype[i] > 0.0))
      error->all(FLERR, iarg + (nh == 1 ? 0 : i - 1), "Smoothing length h must be > 0");
  }

  for (int i = 1; i <= ntypes; i++)
    for (int j = i; j <= ntypes; j++)
      setflag[i][j] = (type2mat[i] >= 0 && type2mat[j] >= 0) ? 1 : 0;
}

void PairSSPH::init_style()
{
  auto fixes = modify->get_fix_by_style("^ssph$");
  if (fixes.empty())
    error->all(FLERR, Error::NOLASTLINE,
               "Pair style ssph requires fix ssph (it holds the per-atom SPH state)");
  fix = dynamic_cast<FixSSPH *>(fixes.front());
  if (!fix) error->all(FLERR, Error::NOLASTLINE, "Pair style ssph: fix ssph has the wrong type");
  // the sound speeds sqrt(K / rho) and the forces take force = mass x distance / time^2
  if (force->ftm2v != 1.0)
    error->all(FLERR, Error::NOLASTLINE,
               "Pair style ssph requires units in which force = mass x distance / time^2 (si, cgs, "
               "lj, micro, nano), not units {}",
               update->unit_style);
  if (domain->dimension == 2 && domain->zperiodic == 0)
    error->all(FLERR, Error::NOLASTLINE, "Pair style ssph in 2d requires a periodic z dimension");

  // the model (the pair style may be given again between runs, its coefficients kept)
  const int ntypes = atom->ntypes;
  std::vector<char> pair_set((ntypes + 1) * (ntypes + 1), 0);    // (this style's pairs under hybrid)
  for (int i = 1; i <= ntypes; i++)
    for (int j = 1; j <= ntypes; j++) pair_set[i * (ntypes + 1) + j] = setflag[std::min(i, j)][std::max(i, j)];
  try {
    model_ = build_model(input, ntypes, domain->dimension, &pair_set);
  } catch (ssph::MaterialError &e) {
    error->all(FLERR, Error::NOLASTLINE, "SSPH material file {}: {}", matfile, e.what());
  } catch (SSPHModelError &e) {
    error->all(FLERR, Error::NOLASTLINE,
               "Pair style ssph artificial_stress spacing {} lies outside the kernel support {} of types {} {}",
               e.dp, e.support, e.i, e.j);
  }
  SSPHModel &m = model_;
  const double stiffness = m.scheme.sound_speed * m.scheme.sound_speed;
  model_ready = true;
  if (!announced && comm->me == 0) {
    const ssph::Scheme d;
    const std::string art = m.plan.artificial
        ? fmt::format("eps {} n {} dp {}", m.scheme.as_eps, m.scheme.as_n, m.scheme.as_dp)
        : "off";
    const bool defaults = m.scheme.correction == d.correction &&
        m.scheme.viscosity == d.viscosity && !m.plan.artificial && m.scheme.sound_speed == 1.0;
    const std::string reduced = m.scheme.sound_speed == 1.0
        ? ""
        : fmt::format(", sound speed x {} (elastic moduli x {:.6g})", m.scheme.sound_speed,
                      stiffness);
    utils::logmesg(lmp,
                   "SSPH scheme: correction {}, viscosity {}, artificial stress {}{} ({}), "
                   "plugin version " SSPH_VERSION "\n",
                   ssph::name(m.scheme.correction), ssph::name(m.scheme.viscosity), art, reduced,
                   defaults ? "the defaults"
                            : fmt::format("defaults: correction {}, viscosity {}, artificial "
                                          "stress off",
                                          ssph::name(d.correction), ssph::name(d.viscosity)));
  }
  announced = true;

  // the force record and what its forward communication sends of it
  const ssph::Plan &plan = m.plan;
  stride = record_stride(plan.force_components);
  comm_first = plan.viscosity ? REC_RHO : REC_CL;
  comm_last = REC_F + plan.force_components;
  comm_forward = comm_last - comm_first + (plan.artificial ? 9 : 0);
  memory->destroy(force_rec);
  memory->destroy(force_rec_art);
  nmax = 0;

  // each thread sums its share of the lists: a team smaller than the threads
  // asked (OMP_THREAD_LIMIT, nested regions) would leave shares unsummed
  const int nthreads = std::max(1, comm->nthreads);
  const int team = SSPHThreads::team(nthreads);
  if (team < nthreads)
    error->all(FLERR, Error::NOLASTLINE,
               "Pair style ssph: {} OpenMP threads were asked (package omp) but the "
               "OpenMP runtime gives {} (OMP_THREAD_LIMIT?)",
               nthreads, team);
  neighbor->add_request(this);
}

double PairSSPH::init_one(int i, int j)
{
  if (setflag[i][j] == 0) error->all(FLERR, Error::NOLASTLINE, "All pair ssph coeffs are not set");
  return 2.0 * model_.h_ij[i * model_.ntp1 + j];
}

/* ---------------------------------------------------------------------- */

// The forces of the state fix ssph updated in its pre_force: the records of
// the owned atoms, their forward communication to the ghosts, the pass.
// Threads (package omp N): each a share of the list, its own forces and
// per-atom virial, reduced after the pass.
void PairSSPH::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);
  if (atom->nmax > nmax) {
    nmax = atom->nmax;
    memory->destroy(force_rec);
    memory->create(force_rec, (bigint) nmax * stride, "pair:force_rec");
    memory->destroy(force_rec_art);
    if (model_.plan.artificial) memory->create(force_rec_art, (bigint) nmax * 9, "pair:force_rec_art");
  }
  const int nlocal = atom->nlocal;
  const int nall = nlocal + atom->nghost;
  const int nthreads = std::max(1, comm->nthreads);
  fit_pairs(pairs, nthreads, list, nthreads, shares);

#if defined(_OPENMP)
#pragma omp parallel num_threads(nthreads)
#endif
  {
    int from, to;
    SSPHThreads::share(nlocal, nthreads, SSPHThreads::id(), from, to);
    pack_records(from, to, true);
  }
  comm->forward_comm(this);
#if defined(_OPENMP)
#pragma omp parallel num_threads(nthreads)
#endif
  {
    int from, to;
    SSPHThreads::share(nall - nlocal, nthreads, SSPHThreads::id(), from, to);
    pack_records(nlocal + from, nlocal + to, false);
  }

  // correction consistent and angular: the pairs inside the support at x(n+1) that the gradient pass of
  // this step found on this list (each pass's once: a second force pass tests the list)
  const ComputeSSPHGradient::Inside &in = fix->gradient->inside;
  inside_pairs = nullptr;
  if (fix->gradient != inside_from) {    // a new fix ssph: its passes count from 0
    inside_from = fix->gradient;
    inside_taken = 0;
  }
  if (in.pass > inside_taken && in.step == update->ntimestep && in.builds == fix->list_builds &&
      in.calls == neighbor->ncalls && in.nall == nall && (int) in.count.size() == list->inum) {
    inside_pairs = &in;
    inside_taken = in.pass;
  }

  const int nclear = force->newton_pair ? nall : nlocal;
  // the dissipative forces per atom (fix ssph's heat tally), with viscosity or artificial stress
  const bool dissipative = model_.plan.viscosity || model_.plan.artificial;
  // (and each atom's share of the viscous heat where a material has the internal energy)
  const int width = model_.plan.internal_energy && model_.plan.viscosity ? 7 : 6;
  if (dissipative && (atom->nmax > nmax_fdiss || width != ndiss)) {
    if (width != ndiss) memory->destroy(fdiss);
    ndiss = width;
    nmax_fdiss = atom->nmax;
    memory->grow(fdiss, nmax_fdiss, ndiss, "pair:fdiss");
  }
  if (!dissipative && fdiss) {
    memory->destroy(fdiss);
    thread_fdiss.release();
    nmax_fdiss = 0;
  }
  if (nthreads > 1) {
    thread_f.fit(nthreads, nall, 3, atom->nmax);
    if (vflag_atom) thread_vatom.fit(nthreads, nall, 6, atom->nmax);
    if (fdiss) thread_fdiss.fit(nthreads, nall, ndiss, atom->nmax);
  }
  std::vector<Tally> tally(nthreads);
  for (auto &t : tally) t.dtmin = std::numeric_limits<double>::max();
#if defined(_OPENMP)
#pragma omp parallel num_threads(nthreads)
#endif
  {
    const int tid = SSPHThreads::id();
    double **f = thread_f.of(tid, atom->f);
    double **va = vflag_atom ? thread_vatom.of(tid, vatom) : nullptr;
    double **fd = fdiss ? thread_fdiss.of(tid, fdiss) : nullptr;
    if (tid > 0) {
      SSPHThreads::Copies::zero(f, nclear, 3);
      if (va) SSPHThreads::Copies::zero(va, nclear, 6);
    }
    if (fd) {    // (the pass's own array, not cleared by LAMMPS: each thread a share of it)
      int zfrom, zto;
      SSPHThreads::share(nclear, nthreads, tid, zfrom, zto);
      for (int i = zfrom; i < zto; i++) std::fill(fdiss[i], fdiss[i] + ndiss, 0.0);
      if (tid > 0) SSPHThreads::Copies::zero(fd, nclear, ndiss);
    }
#if defined(_OPENMP)
#pragma omp barrier
#endif
    int from, to;
    from = shares[tid];
    to = shares[tid + 1];
    if (force->newton_pair)
      force_pass_of_plan<1>(from, to, f, va, fd, tally[tid]);
    else
      force_pass_of_plan<0>(from, to, f, va, fd, tally[tid]);
#if defined(_OPENMP)
#pragma omp barrier
#endif
    if (nthreads > 1) {
      thread_f.reduce(atom->f, nclear, 3);
      if (va) thread_vatom.reduce(vatom, nclear, 6);
      if (fd) thread_fdiss.reduce(fdiss, nclear, ndiss);
    }
  }
  if (fdiss && force->newton_pair) comm->reverse_comm(this);
  heat_power = art_power = 0.0;
  dt_cfl = std::numeric_limits<double>::max();
  for (const auto &t : tally) {
    heat_power += t.heat;
    art_power += t.art_power;
    if (t.dtmin < dt_cfl) {
      dt_cfl = t.dtmin;
      dt_cfl_tag = t.dttag;
    }
    if (vflag_global)
      for (int k = 0; k < 6; k++) virial[k] += t.virial[k];
  }
  if (!warned_courant && !update->setupflag) check_courant();
  if (!warned_slow && update->ntimestep == update->firststep + 1) check_slow_step();
  if (vflag_fdotr) virial_fdotr_compute();
}

// A step above the signal-time limit h/(c_L + approach speed) of the pairs
// (Courant factor 1) is unstable: WARNING once, naming the atom and the step.
void PairSSPH::check_courant()
{
  struct {
    double value;
    int rank;
  } in{dt_cfl, comm->me}, out{};
  MPI_Allreduce(&in, &out, 1, MPI_DOUBLE_INT, MPI_MINLOC, world);
  if (update->dt <= out.value) return;
  tagint atom_id = dt_cfl_tag;
  MPI_Bcast(&atom_id, 1, MPI_LMP_TAGINT, out.rank, world);
  if (comm->me == 0)
    error->warning(
        FLERR,
        "Pair style ssph: the time step {} exceeds the signal-time limit {} of atom {} at step {} "
        "(Courant factor {:.3g}): the integration is unstable; use fix ssph/adjust_dt or a smaller "
        "timestep",
        update->dt, out.value, atom_id, update->ntimestep, update->dt / out.value);
  warned_courant = true;
}

// A fixed step far below the signal-time limit (a forgotten timestep: units
// si's default is 1e-8 s) advances nothing visible: WARNING once, at the first
// step of a run, unless fix ssph/adjust_dt chooses the step.
void PairSSPH::check_slow_step()
{
  if (!modify->get_fix_by_style("^ssph/adjust_dt").empty() ||
      !modify->get_fix_by_style("^dt/reset").empty())
    return;
  double limit;
  MPI_Allreduce(&dt_cfl, &limit, 1, MPI_DOUBLE, MPI_MIN, world);
  if (limit == std::numeric_limits<double>::max() || update->dt >= 1e-3 * limit) return;
  warned_slow = true;
  // (LAMMPS's defaults of the unit styles pair ssph accepts; a restart keeps dt_default set)
  const std::string units = update->unit_style;
  const double unit_dt = units == "lj" ? 0.005
      : units == "micro"               ? 2.0
      : units == "nano"                ? 0.00045
                                       : 1e-8;    // si, cgs
  const bool lammps_default = update->dt_default && update->dt == unit_dt;
  if (comm->me == 0)
    error->warning(FLERR,
                   "Pair style ssph: the time step {}{} is {:.2g} of the signal-time limit {:.4g} "
                   "(Courant factor 1) at this step: 1000 steps advance {:.3g}, {:.3g} signal "
                   "times; set timestep to about 0.3 of the limit (less if the scene will speed "
                   "up) or use fix ssph/adjust_dt",
                   update->dt, lammps_default ? " (the default timestep of these units)" : "",
                   update->dt / limit, limit, 1000.0 * update->dt, 1000.0 * update->dt / limit);
}

// the force pass compiled for the force stress's components and the artificial stress
template <int NEWTON>
void PairSSPH::force_pass_of_plan(int iifrom, int iito, double **f, double **va, double **fd, Tally &tally)
{
  switch (model_.scheme.viscosity) {
    case ssph::ViscosityMode::OFF:
      force_pass_of_stress<NEWTON, 0>(iifrom, iito, f, va, fd, tally);
      break;
    case ssph::ViscosityMode::STANDARD:
      force_pass_of_stress<NEWTON, 1>(iifrom, iito, f, va, fd, tally);
      break;
    default:
      force_pass_of_stress<NEWTON, 2>(iifrom, iito, f, va, fd, tally);
  }
}

// the force pass compiled for the viscosity (AV: 0 off, 1 standard, 2 switched),
// the force stress's components and the artificial stress
template <int NEWTON, int AV>
void PairSSPH::force_pass_of_stress(int iifrom, int iito, double **f, double **va, double **fd,
                                     Tally &tally)
{
  const ssph::Plan &plan = model_.plan;
  if (plan.artificial)
    force_pass<NEWTON, AV, 1, 9>(iifrom, iito, f, va, fd, tally);
  else if (plan.force_components == 1)
    force_pass<NEWTON, AV, 0, 1>(iifrom, iito, f, va, fd, tally);
  else if (plan.force_components == 6)
    force_pass<NEWTON, AV, 0, 6>(iifrom, iito, f, va, fd, tally);
  else
    force_pass<NEWTON, AV, 0, 9>(iifrom, iito, f, va, fd, tally);
}

// NF components of the force stress F per atom in the records: 1 (F = f I,
// no strength), 6 (symmetric: correction off or rates), 9 (row-major)
// (out of line: inlined into the threads' region it is slower)
template <int NEWTON, int AV, int ART, int NF>
__attribute__((noinline)) void PairSSPH::force_pass(int iifrom, int iito, double **f, double **va,
                                                    double **fd, Tally &tally)
{
  int *type = atom->type;
  constexpr int stride = record_stride(NF);
  const double *rec = force_rec;
  const SSPHModel &m = model_;
  double dtmin = tally.dtmin;
  tagint limiting = tally.dttag;    // the atom of the smallest signal time
  // energy bookkeeping with the velocities w of the step: the heat power of the
  // viscosity and the power of the artificial stress forces
  double heat = 0.0, art_pow = 0.0;

  const int *ilist = list->ilist;
  SSPHPairs &p = pairs[SSPHThreads::id()];
  const ComputeSSPHGradient::Inside *inside = inside_pairs;
  for (int ii = iifrom; ii < iito; ii++) {
    const int i = ilist[ii];
    const int itype = type[i];
    if (m.type2mat[itype] < 0) continue;
    const double *reci = rec + stride * i;
    ForceAtom<NF> a;
    a.type = itype;
    for (int c = 0; c < 3; c++) a.w[c] = reci[REC_W + c];
    a.m = reci[REC_M];
    for (int c = 0; c < NF; c++) a.F[c] = reci[REC_F + c];
    if (ART)
      for (int c = 0; c < 9; c++) a.R[c] = force_rec_art[9 * i + c];
    a.cl = reci[REC_CL];
    a.cs = reci[REC_CS];
    a.rho = reci[REC_RHO];
    // atoms without neighbours still limit the step by their own signal time
    if (m.h[itype] / a.cl < dtmin) {
      dtmin = m.h[itype] / a.cl;
      limiting = atom->tag[i];
    }

    int n;
    // (an atom's pairs never outnumber its list entries, for which the pairs' arrays are sized)
    if (inside && inside->count[ii] <= list->numneigh[i]) {
      n = inside->count[ii];
      p.take<stride>(inside->j.data() + inside->start[ii], n, type, reci + REC_X, rec + REC_X);
    } else {
      n = p.gather<stride>(list, i, type, cutsq[itype], m.uniform_kernel, reci + REC_X, rec + REC_X);
    }
    p.kernel_gradients(m, itype, n);
    pair_forces<NEWTON, AV, ART, NF>(a, p, n);
    // the largest signal speed over h of i's pairs: one division per atom, not per pair
    const double rate_max = sum_pair_forces<NEWTON, AV, ART>(i, p, n, f, va, fd, tally, heat, art_pow);
    if (rate_max * dtmin > 1.0) {
      dtmin = 1.0 / rate_max;
      limiting = atom->tag[i];
    }
  }
  tally.dtmin = dtmin;
  tally.dttag = limiting;
  tally.heat += heat;
  tally.art_power += art_pow;
}

// The forces, heat and signal rates of atom a's n pairs, into the pairs' arrays:
// a loop without stores to shared arrays, which the compiler vectorises (the
// neighbours' records by gathers).  One loop, kept whole (about 100 lines):
// the vectoriser takes it as a unit, and its branches are the template's.
template <int NEWTON, int AV, int ART, int NF>
__attribute__((always_inline)) inline void PairSSPH::pair_forces(const ForceAtom<NF> &a, SSPHPairs &p, int n)
{
  constexpr int stride = record_stride(NF);
  const SSPHModel &m = model_;
  const int nlocal = atom->nlocal;
  const int as_n = m.scheme.as_n;
  const double *art = force_rec_art;
  constexpr ssph::ViscosityMode av_mode = AV == 0
      ? ssph::ViscosityMode::OFF
      : (AV == 1 ? ssph::ViscosityMode::STANDARD : ssph::ViscosityMode::SWITCHED);
  const int itype = a.type;
  const double wxi = a.w[0], wyi = a.w[1], wzi = a.w[2];
  const double mi = a.m, csi = a.cs, cli = a.cl, rhoi = a.rho;
  const int *__restrict pj = p.j.data();
  const int *__restrict pjt = p.jtype.data();
  const double *__restrict pdx = p.dx.data(), *__restrict pdy = p.dy.data(),
                           *__restrict pdz = p.dz.data(), *__restrict prsq = p.rsq.data(),
                           *__restrict pdwr = p.dwr.data(), *__restrict prinv = p.rinv.data(),
                           *__restrict pr = p.r.data();
  double *__restrict ofx = p.fx.data(), *__restrict ofy = p.fy.data(),
                     *__restrict ofz = p.fz.data(), *__restrict oheat = p.heat.data(),
                     *__restrict orate = p.rate.data(), *__restrict o_art_power = p.art_power.data(),
                     *__restrict ovisc = p.visc.data(), *__restrict oax = p.ax.data(),
                     *__restrict oay = p.ay.data(), *__restrict oaz = p.az.data();
  const double *__restrict rvec = force_rec;
  const double *__restrict hrow = m.row(m.h_ij, itype), *__restrict ihrow = m.row(m.inv_h_ij, itype),
                           *__restrict arow = m.row(m.alpha_ij, itype), *__restrict brow = m.row(m.beta_ij, itype);
#pragma GCC ivdep
  for (int k = 0; k < n; k++) {
    const int j = pj[k];
    const int jtype = pjt[k];
    const int rj = stride * j;    // (an index, not a pointer: the loads become gathers)
    const double delx = pdx[k], dely = pdy[k], delz = pdz[k];
    const double dwr = pdwr[k];
    const double gx = dwr * delx, gy = dwr * dely, gz = dwr * delz;    // grad_i W_ij

    // v_ij . x_ij with the step's velocities
    const double dvx = wxi - rvec[rj + REC_W], dvy = wyi - rvec[rj + REC_W + 1], dvz = wzi - rvec[rj + REC_W + 2];
    const double vdotx = dvx * delx + dvy * dely + dvz * delz;
    const double pi_ij = ssph::monaghan_pi(av_mode, vdotx, prsq[k], hrow[jtype],
                                           0.5 * (csi + rvec[rj + REC_CS]), 0.5 * (rhoi + rvec[rj + REC_RHO]),
                                           arow[jtype], brow[jtype]);

    // dv_i/dt = sum_j m_j (F_i + F_j - Pi_ij I) grad_i W_ij, F = (Q S R - p I)/rho^2
    const double mm = mi * rvec[rj + REC_M];
    // with newton off a pair with a ghost atom is also computed on its owner's rank: half each
    const double weight = (NEWTON || j < nlocal) ? 1.0 : 0.5;
    oheat[k] = weight * mm * pi_ij * dwr * vdotx;
    if (AV) ovisc[k] = mm * pi_ij;
    double fx, fy, fz;
    if (NF == 1) {
      const double t = a.F[0] + rvec[rj + REC_F] - pi_ij;
      fx = mm * t * gx;
      fy = mm * t * gy;
      fz = mm * t * gz;
    } else if (NF == 6) {    // xx yy zz xy xz yz
      double t[6];
      for (int c = 0; c < 6; c++) t[c] = a.F[c] + rvec[rj + REC_F + c];
      t[0] -= pi_ij;
      t[1] -= pi_ij;
      t[2] -= pi_ij;
      fx = mm * (t[0] * gx + t[3] * gy + t[4] * gz);
      fy = mm * (t[3] * gx + t[1] * gy + t[5] * gz);
      fz = mm * (t[4] * gx + t[5] * gy + t[2] * gz);
    } else {
      double t[9];
      for (int c = 0; c < 9; c++) t[c] = a.F[c] + rvec[rj + REC_F + c];
      t[0] -= pi_ij;
      t[4] -= pi_ij;
      t[8] -= pi_ij;
      if (ART) {    // + (R_i + R_j) f_ij^n, f = W(r)/W(dp), R in its force form
        const double fn = ssph::artificial_stress_factor(m.kernel_of(itype, jtype).w(pr[k]),
                                                         m.inv_wdp_of(itype, jtype), as_n);
        const double *Rj = art + 9 * j;
        double ar[9];
        for (int c = 0; c < 9; c++) ar[c] = fn * (a.R[c] + Rj[c]);
        for (int c = 0; c < 9; c++) t[c] += ar[c];
        const double ax = mm * (ar[0] * gx + ar[1] * gy + ar[2] * gz),
                     ay = mm * (ar[3] * gx + ar[4] * gy + ar[5] * gz),
                     az = mm * (ar[6] * gx + ar[7] * gy + ar[8] * gz);
        o_art_power[k] = weight * (dvx * ax + dvy * ay + dvz * az);
        oax[k] = ax;
        oay[k] = ay;
        oaz[k] = az;
      }
      fx = mm * (t[0] * gx + t[1] * gy + t[2] * gz);
      fy = mm * (t[3] * gx + t[4] * gy + t[5] * gz);
      fz = mm * (t[6] * gx + t[7] * gy + t[8] * gz);
    }
    ofx[k] = fx;
    ofy[k] = fy;
    ofz[k] = fz;
    // time step: signal speed of the pair over its h
    const double approach = vdotx < 0.0 ? -vdotx * prinv[k] : 0.0;
    orate[k] = (0.5 * (cli + rvec[rj + REC_CL]) + approach) * ihrow[jtype];
  }
}

// The sums of atom i's n pairs in the pairs' order, as one loop would add them:
// the forces on i and (with newton, or owned) on j, the dissipative forces, the
// heat and artificial-stress power, the virial; returns the largest signal rate.
template <int NEWTON, int AV, int ART>
__attribute__((always_inline)) inline double PairSSPH::sum_pair_forces(int i, SSPHPairs &p, int n, double **f,
                                                                       double **va, double **fd, Tally &tally,
                                                                       double &heat, double &art_pow)
{
  const int nlocal = atom->nlocal;
  double *vg = tally.virial;
  double *f0 = f[0];    // f as 3 per atom (LAMMPS's arrays are contiguous)
  const int *__restrict pj = p.j.data();
  const double *__restrict pdx = p.dx.data(), *__restrict pdy = p.dy.data(), *__restrict pdz = p.dz.data(),
                           *__restrict pdwr = p.dwr.data();
  const double *__restrict ofx = p.fx.data(), *__restrict ofy = p.fy.data(), *__restrict ofz = p.fz.data(),
                           *__restrict oheat = p.heat.data(), *__restrict orate = p.rate.data(),
                           *__restrict o_art_power = p.art_power.data(), *__restrict ovisc = p.visc.data(),
                           *__restrict oax = p.ax.data(), *__restrict oay = p.ay.data(),
                           *__restrict oaz = p.az.data();
  double fxi = 0.0, fyi = 0.0, fzi = 0.0;
  double rate_max = 0.0;
  double fdi[7] = {0, 0, 0, 0, 0, 0, 0};
  const bool heat_share = ndiss == 7;
  for (int k = 0; k < n; k++) {
    const int j = pj[k];
    const double fx = ofx[k], fy = ofy[k], fz = ofz[k];
    heat += oheat[k];
    if (ART) art_pow += o_art_power[k];
    // the pair's viscous and artificial-stress forces on i (-j); (most pairs of
    // the switched viscosity have none: skipped)
    if (AV && ovisc[k] != 0.0) {
      const double t = -ovisc[k] * pdwr[k];
      const double d[3] = {t * pdx[k], t * pdy[k], t * pdz[k]};
      for (int c = 0; c < 3; c++) fdi[c] += d[c];
      if (NEWTON || j < nlocal)
        for (int c = 0; c < 3; c++) fd[j][c] -= d[c];
      // half the pair's heat to each atom (oheat is half of it on each rank of a pair with a ghost, newton off)
      if (heat_share) {
        const double half = (NEWTON || j < nlocal) ? 0.5 * oheat[k] : oheat[k];
        fdi[6] += half;
        if (NEWTON || j < nlocal) fd[j][6] += half;
      }
    }
    if (ART) {
      const double d[3] = {oax[k], oay[k], oaz[k]};
      for (int c = 0; c < 3; c++) fdi[3 + c] += d[c];
      if (NEWTON || j < nlocal)
        for (int c = 0; c < 3; c++) fd[j][3 + c] -= d[c];
    }
    fxi += fx;
    fyi += fy;
    fzi += fz;
    if (NEWTON || j < nlocal) {
      double *fj = f0 + 3 * j;
      fj[0] -= fx;
      fj[1] -= fy;
      fj[2] -= fz;
    }
    // virial of the pair force (global with newton off, per atom: compute stress/atom),
    // as Pair::ev_tally_xyz, into the thread's own sums
    if (vflag_either) {
      const double delx = pdx[k], dely = pdy[k], delz = pdz[k];
      const double v[6] = {delx * fx, dely * fy, delz * fz, delx * fy, delx * fz, dely * fz};
      if (vflag_global) {
        const double share_v = NEWTON ? 1.0 : 0.5 * ((i < nlocal) + (j < nlocal));
        for (int c = 0; c < 6; c++) vg[c] += share_v * v[c];
      }
      if (vflag_atom) {
        for (int c = 0; c < 6; c++) va[i][c] += 0.5 * v[c];
        if (NEWTON || j < nlocal)
          for (int c = 0; c < 6; c++) va[j][c] += 0.5 * v[c];
      }
    }
    rate_max = std::max(rate_max, orate[k]);
  }
  f[i][0] += fxi;
  f[i][1] += fyi;
  f[i][2] += fzi;
  if (AV || ART)
    for (int c = 0; c < ndiss; c++) fd[i][c] += fdi[c];
  return rate_max;
}

// the records of the force pass: the owned atoms' whole record (x, m, w and
// fix ssph's update); the ghosts' x, and m, w of the gradient pass's record
// (the rest came with the forward communication)
void PairSSPH::pack_records(int from, int to, bool owned)
{
  double **x = atom->x, **v_chord = fix->v_chord, **fs = fix->fstress;
  const double *rmass = atom->rmass, *mass = atom->mass;
  const int *type = atom->type;
  const int nf = model_.plan.force_components;
  const double *gradient_rec = fix->gradient->rec;
  constexpr int GR = ComputeSSPHGradient::GREC;
  for (int i = from; i < to; i++) {
    double *r = force_rec + stride * i;
    for (int k = 0; k < 3; k++) r[REC_X + k] = x[i][k];
    for (int k = comm_last; k < stride; k++) r[k] = 0.0;
    if (!owned) {
      r[REC_M] = gradient_rec[GR * i + ComputeSSPHGradient::GM];
      for (int k = 0; k < 3; k++) r[REC_W + k] = gradient_rec[GR * i + ComputeSSPHGradient::GW + k];
      // without viscosity rho and cs are not sent; the pass does not read them
      if (comm_first != REC_RHO) r[REC_RHO] = r[REC_CS] = 0.0;
      continue;
    }
    r[REC_M] = rmass ? rmass[i] : mass[type[i]];
    for (int k = 0; k < 3; k++) r[REC_W + k] = v_chord[i][k];
    r[REC_RHO] = fix->rho[i];
    r[REC_CS] = fix->cs[i];
    r[REC_CL] = fix->cl[i];
    const double *F = fs[i];
    if (nf == 1) {
      r[REC_F] = F[0];
    } else if (nf == 6) {
      r[REC_F] = F[0];
      r[REC_F + 1] = F[4];
      r[REC_F + 2] = F[8];
      r[REC_F + 3] = F[1];
      r[REC_F + 4] = F[2];
      r[REC_F + 5] = F[5];
    } else {
      for (int k = 0; k < 9; k++) r[REC_F + k] = F[k];
    }
    if (model_.plan.artificial)
      for (int k = 0; k < 9; k++) force_rec_art[9 * i + k] = fix->Rf[i][k];
  }
}

/* ---------------------------------------------------------------------- */

// forward communication: the columns of the force record from rho (cl
// without viscosity) to the end of F and the artificial stress
int PairSSPH::pack_forward_comm(int n, int *slist, double *buf, int, int *)
{
  int m = 0;
  for (int ii = 0; ii < n; ii++) {
    const double *r = force_rec + stride * slist[ii];
    for (int k = comm_first; k < comm_last; k++) buf[m++] = r[k];
    if (force_rec_art)
      for (int k = 0; k < 9; k++) buf[m++] = force_rec_art[9 * slist[ii] + k];
  }
  return m;
}

void PairSSPH::unpack_forward_comm(int n, int first, double *buf)
{
  int m = 0;
  for (int i = first; i < first + n; i++) {
    double *r = force_rec + stride * i;
    for (int k = comm_first; k < comm_last; k++) r[k] = buf[m++];
    if (force_rec_art)
      for (int k = 0; k < 9; k++) force_rec_art[9 * i + k] = buf[m++];
  }
}

// the dissipative forces of the ghosts to their owners (newton on)
int PairSSPH::pack_reverse_comm(int n, int first, double *buf)
{
  int m = 0;
  for (int i = first; i < first + n; i++)
    for (int c = 0; c < ndiss; c++) buf[m++] = fdiss[i][c];
  return m;
}

void PairSSPH::unpack_reverse_comm(int n, int *list, double *buf)
{
  int m = 0;
  for (int i = 0; i < n; i++)
    for (int c = 0; c < ndiss; c++) fdiss[list[i]][c] += buf[m++];
}

void *PairSSPH::extract(const char *str, int &dim)
{
  dim = 0;
  if (strcmp(str, "ssph/dt_cfl") == 0) return &dt_cfl;
  if (strcmp(str, "ssph/dt_cfl_tag") == 0) return &dt_cfl_tag;
  if (strcmp(str, "ssph/h") == 0) {
    dim = 1;
    return input.h.data();
  }
  return nullptr;
}

double PairSSPH::memory_usage()
{
  return (double) nmax * (stride + (force_rec_art ? 9 : 0)) * sizeof(double) +
      (double) nmax_fdiss * ndiss * sizeof(double);
}
