/* ----------------------------------------------------------------------
   SSPH plugin: fix ssph -- per-atom SPH state and its time integration
------------------------------------------------------------------------- */

#include "fix_ssph.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "pair.h"
#include "update.h"

#include "physics/eos.h"

#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;

FixSSPH::FixSSPH(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), dtv(0.0), dtf(0.0), dt_step(0.0), nmax_store(0),
    rho(nullptr), S(nullptr), eos(nullptr), fsave(nullptr), vsave(nullptr), saved(nullptr), w(nullptr),
    hd(nullptr), xprev(nullptr), fstress(nullptr), pressure(nullptr), cs(nullptr), cl(nullptr),
    drho(nullptr), dS(nullptr), nneigh(nullptr), corrected(nullptr)
{
  if (narg > 3) error->all(FLERR, 3, "Illegal fix ssph command: unknown keyword {}", arg[3]);

  time_integrate = 1;
  restart_peratom = 1;
  restart_global = 1;
  vector_flag = 1;
  size_vector = 2;
  global_freq = 1;
  extvector = 1;
  energy_local[0] = energy_local[1] = 0.0;
  create_attribute = 1;

  FixSSPH::grow_arrays(atom->nmax);
  atom->add_callback(Atom::GROW);
  atom->add_callback(Atom::RESTART);
  for (int i = 0; i < atom->nlocal; i++) FixSSPH::set_arrays(i);
}

FixSSPH::~FixSSPH()
{
  atom->delete_callback(id, Atom::GROW);
  atom->delete_callback(id, Atom::RESTART);
  memory->destroy(rho);
  memory->destroy(S);
  memory->destroy(eos);
  memory->destroy(fsave);
  memory->destroy(vsave);
  memory->destroy(saved);
  memory->destroy(w);
  memory->destroy(hd);
  memory->destroy(xprev);
  memory->destroy(fstress);
  memory->destroy(pressure);
  memory->destroy(cs);
  memory->destroy(cl);
  memory->destroy(drho);
  memory->destroy(dS);
  memory->destroy(nneigh);
  memory->destroy(corrected);
}

int FixSSPH::setmask()
{
  // PRE_FORCE only for setup_pre_force (pre_force itself is a no-op)
  return INITIAL_INTEGRATE | POST_INTEGRATE | PRE_FORCE | POST_FORCE | FINAL_INTEGRATE;
}

void FixSSPH::init()
{
  if (modify->get_fix_by_style("^ssph$").size() > 1)
    error->all(FLERR, Error::NOLASTLINE, "There must be only one fix ssph");
  if (!force->pair || !force->pair_match("^ssph", 0))
    error->all(FLERR, Error::NOLASTLINE, "Fix ssph requires pair style ssph");
  if (utils::strmatch(update->integrate_style, "^respa"))
    error->all(FLERR, Error::NOLASTLINE, "Fix ssph does not support run_style respa");
  reset_dt();
}

void FixSSPH::reset_dt()
{
  dtv = update->dt;
  dtf = 0.5 * update->dt * force->ftm2v;
}

// The setup force evaluation sees the state of step n as it is: the pair
// computes rates from v for output, but advances nothing.
void FixSSPH::setup_pre_force(int)
{
  dt_step = 0.0;
  double **v = atom->v;
  for (int i = 0; i < atom->nlocal; i++)
    for (int k = 0; k < 3; k++) {
      w[i][k] = v[i][k];
      hd[i][k] = 0.0;
    }
}

// The continuing run computed the force of step n with the velocity v(n-1/2)
// (artificial viscosity); setup had only v(n).  Where the velocity is
// unchanged since that step, carry the force over, so that "run 200" equals
// "run 100; run 100" and a restart continues exactly.
void FixSSPH::setup(int)
{
  double **x = atom->x;
  double **v = atom->v;
  double **f = atom->f;
  for (int i = 0; i < atom->nlocal; i++) {
    const bool keep = saved[i] && v[i][0] == vsave[i][0] && v[i][1] == vsave[i][1] &&
        v[i][2] == vsave[i][2];
    if (keep)
      for (int k = 0; k < 3; k++) f[i][k] = fsave[i][k];
    for (int k = 0; k < 3; k++) xprev[i][k] = x[i][k];
  }
}

void FixSSPH::initial_integrate(int)
{
  double **x = atom->x;
  double **v = atom->v;
  double **f = atom->f;
  double *rmass = atom->rmass;
  double *mass = atom->mass;
  int *type = atom->type;
  int *mask = atom->mask;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const double dtfm = dtf / (rmass ? rmass[i] : mass[type[i]]);
    for (int k = 0; k < 3; k++) {
      v[i][k] += dtfm * f[i][k];
      x[i][k] += dtv * v[i][k];
    }
  }
}

// After every fix has moved its atoms: the displacement of the step.
void FixSSPH::post_integrate()
{
  double **x = atom->x;
  const double idt = 1.0 / dtv;
  for (int i = 0; i < atom->nlocal; i++)
    for (int k = 0; k < 3; k++) {
      const double d = x[i][k] - xprev[i][k];
      w[i][k] = d * idt;
      hd[i][k] = 0.5 * d;
    }
  dt_step = dtv;
}

void FixSSPH::post_force(int)
{
  double **f = atom->f;
  for (int i = 0; i < atom->nlocal; i++)
    for (int k = 0; k < 3; k++) fsave[i][k] = f[i][k];
}

void FixSSPH::final_integrate()
{
  double **x = atom->x;
  double **v = atom->v;
  double **f = atom->f;
  double *rmass = atom->rmass;
  double *mass = atom->mass;
  int *type = atom->type;
  int *mask = atom->mask;
  for (int i = 0; i < atom->nlocal; i++) {
    if (mask[i] & groupbit) {
      const double dtfm = dtf / (rmass ? rmass[i] : mass[type[i]]);
      for (int k = 0; k < 3; k++) v[i][k] += dtfm * f[i][k];
    }
    for (int k = 0; k < 3; k++) {
      vsave[i][k] = v[i][k];
      xprev[i][k] = x[i][k];
    }
    saved[i] = 1;
  }
}

/* ---------------------------------------------------------------------- */

void FixSSPH::grow_arrays(int nmax)
{
  memory->grow(rho, nmax, "ssph:rho");
  memory->grow(S, nmax, 6, "ssph:S");
  memory->grow(eos, nmax, ssph::max_eos_state, "ssph:eos");
  memory->grow(fsave, nmax, 3, "ssph:fsave");
  memory->grow(vsave, nmax, 3, "ssph:vsave");
  memory->grow(saved, nmax, "ssph:saved");
  memory->grow(w, nmax, 3, "ssph:w");
  memory->grow(hd, nmax, 3, "ssph:hd");
  memory->grow(xprev, nmax, 3, "ssph:xprev");
  memory->grow(fstress, nmax, 9, "ssph:fstress");
  memory->grow(pressure, nmax, "ssph:pressure");
  memory->grow(cs, nmax, "ssph:cs");
  memory->grow(cl, nmax, "ssph:cl");
  memory->grow(drho, nmax, "ssph:drho");
  memory->grow(dS, nmax, 6, "ssph:dS");
  memory->grow(nneigh, nmax, "ssph:nneigh");
  memory->grow(corrected, nmax, "ssph:corrected");
  // transient values beyond the old size stay defined
  for (int i = nmax_store; i < nmax; i++) {
    pressure[i] = cs[i] = cl[i] = drho[i] = 0.0;
    for (int k = 0; k < 6; k++) dS[i][k] = 0.0;
    for (int k = 0; k < 9; k++) fstress[i][k] = 0.0;
    for (int k = 0; k < 3; k++) xprev[i][k] = 0.0;
    nneigh[i] = corrected[i] = 0;
  }
  nmax_store = nmax;
}

void FixSSPH::copy_arrays(int i, int j, int)
{
  rho[j] = rho[i];
  saved[j] = saved[i];
  memcpy(S[j], S[i], 6 * sizeof(double));
  memcpy(eos[j], eos[i], ssph::max_eos_state * sizeof(double));
  memcpy(fsave[j], fsave[i], 3 * sizeof(double));
  memcpy(vsave[j], vsave[i], 3 * sizeof(double));
  memcpy(w[j], w[i], 3 * sizeof(double));
  memcpy(hd[j], hd[i], 3 * sizeof(double));
  memcpy(xprev[j], xprev[i], 3 * sizeof(double));
}

// New atoms (create_atoms after the fix): density unset (the pair sets rho0
// and the EOS history of the atom's material), stress-free, at rest.
void FixSSPH::set_arrays(int i)
{
  rho[i] = 0.0;
  for (int k = 0; k < ssph::max_eos_state; k++) eos[i][k] = 0.0;
  saved[i] = 0;
  for (int k = 0; k < 6; k++) S[i][k] = 0.0;
  for (int k = 0; k < 3; k++) {
    fsave[i][k] = vsave[i][k] = w[i][k] = hd[i][k] = 0.0;
    xprev[i][k] = atom->x[i][k];
  }
}

// The persistent state, in the order of exchange and restart records:
// rho, S(6), eos(max_eos_state), fsave(3), vsave(3), saved
int FixSSPH::pack_state(int i, double *buf) const
{
  int m = 0;
  buf[m++] = rho[i];
  for (int k = 0; k < 6; k++) buf[m++] = S[i][k];
  for (int k = 0; k < ssph::max_eos_state; k++) buf[m++] = eos[i][k];
  for (int k = 0; k < 3; k++) buf[m++] = fsave[i][k];
  for (int k = 0; k < 3; k++) buf[m++] = vsave[i][k];
  buf[m++] = saved[i];
  return m;
}

int FixSSPH::unpack_state(int i, const double *buf)
{
  int m = 0;
  rho[i] = buf[m++];
  for (int k = 0; k < 6; k++) S[i][k] = buf[m++];
  for (int k = 0; k < ssph::max_eos_state; k++) eos[i][k] = buf[m++];
  for (int k = 0; k < 3; k++) fsave[i][k] = buf[m++];
  for (int k = 0; k < 3; k++) vsave[i][k] = buf[m++];
  saved[i] = static_cast<int>(buf[m++]);
  return m;
}

// exchange: the persistent state plus w and hd, which live from
// post_integrate (before the exchange) to the force evaluation
int FixSSPH::pack_exchange(int i, double *buf)
{
  int m = pack_state(i, buf);
  for (int k = 0; k < 3; k++) buf[m++] = w[i][k];
  for (int k = 0; k < 3; k++) buf[m++] = hd[i][k];
  return m;
}

int FixSSPH::unpack_exchange(int i, double *buf)
{
  int m = unpack_state(i, buf);
  for (int k = 0; k < 3; k++) w[i][k] = buf[m++];
  for (int k = 0; k < 3; k++) hd[i][k] = buf[m++];
  return m;
}

// restart record: count, then the persistent state
int FixSSPH::pack_restart(int i, double *buf)
{
  buf[0] = 1 + pack_state(i, buf + 1);
  return static_cast<int>(buf[0]);
}

void FixSSPH::unpack_restart(int nlocal, int nth)
{
  double **extra = atom->extra;
  int m = 0;
  for (int i = 0; i < nth; i++) m += static_cast<int>(extra[nlocal][m]);
  unpack_state(nlocal, &extra[nlocal][m + 1]);
}

int FixSSPH::maxsize_restart()
{
  return 1 + 1 + 6 + ssph::max_eos_state + 3 + 3 + 1;
}

int FixSSPH::size_restart(int)
{
  return maxsize_restart();
}

double FixSSPH::memory_usage()
{
  return (double) atom->nmax * (1 + 6 + ssph::max_eos_state + 3 + 3 + 3 + 3 + 3 + 9 + 4 + 6) * sizeof(double) +
      (double) atom->nmax * 3 * sizeof(int);
}

/* ---------------------------------------------------------------------- */

double FixSSPH::compute_vector(int n)
{
  double all = 0.0;
  MPI_Allreduce(&energy_local[n], &all, 1, MPI_DOUBLE, MPI_SUM, world);
  return all;
}

// the global sums go to rank 0's share on reading
void FixSSPH::write_restart(FILE *fp)
{
  double all[2];
  MPI_Allreduce(energy_local, all, 2, MPI_DOUBLE, MPI_SUM, world);
  if (comm->me == 0) {
    int size = 2 * sizeof(double);
    fwrite(&size, sizeof(int), 1, fp);
    fwrite(all, sizeof(double), 2, fp);
  }
}

void FixSSPH::restart(char *buf)
{
  const auto *all = reinterpret_cast<double *>(buf);
  energy_local[0] = comm->me == 0 ? all[0] : 0.0;
  energy_local[1] = comm->me == 0 ? all[1] : 0.0;
}
