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

#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;

FixSSPH::FixSSPH(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), dt_predict(0.0), nmax_store(0), restored_from_file(false),
    derivs_valid(false), rho(nullptr), S(nullptr), drho(nullptr), dS(nullptr), vest(nullptr),
    fsave(nullptr), vsave(nullptr), saved(nullptr), rho_star(nullptr), sig(nullptr),
    pressure(nullptr), cs(nullptr), cl(nullptr), drho_new(nullptr), dS_new(nullptr),
    nneigh(nullptr), corrected(nullptr), nfallback_local(0)
{
  if (narg > 3) error->all(FLERR, 3, "Illegal fix ssph command: unknown keyword {}", arg[3]);

  time_integrate = 1;
  restart_peratom = 1;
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
  memory->destroy(drho);
  memory->destroy(dS);
  memory->destroy(vest);
  memory->destroy(fsave);
  memory->destroy(vsave);
  memory->destroy(saved);
  memory->destroy(rho_star);
  memory->destroy(sig);
  memory->destroy(pressure);
  memory->destroy(cs);
  memory->destroy(cl);
  memory->destroy(drho_new);
  memory->destroy(dS_new);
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
  reset_dt();
}

void FixSSPH::reset_dt()
{
  dtv = update->dt;
  dtf = 0.5 * update->dt * force->ftm2v;
}

// The setup force evaluation sees the full-step state: no prediction.
void FixSSPH::setup_pre_force(int)
{
  dt_predict = 0.0;
  double **v = atom->v;
  for (int i = 0; i < atom->nlocal; i++)
    for (int k = 0; k < 3; k++) vest[i][k] = v[i][k];
}

// The setup force evaluation used v(n) and rho(n); the continuing run of the
// previous step used the predicted state.  Where the atom's velocity is
// unchanged since that step, carry its rates and force over, so that
// "run 200" equals "run 100; run 100" and a restart continues exactly.
void FixSSPH::setup(int)
{
  double **v = atom->v;
  double **f = atom->f;
  const int nlocal = atom->nlocal;
  for (int i = 0; i < nlocal; i++) {
    const bool keep = saved[i] && v[i][0] == vsave[i][0] && v[i][1] == vsave[i][1] &&
        v[i][2] == vsave[i][2];
    if (keep) {
      for (int k = 0; k < 3; k++) f[i][k] = fsave[i][k];
    } else {
      drho[i] = drho_new[i];
      for (int k = 0; k < 6; k++) dS[i][k] = dS_new[i][k];
    }
  }
  restored_from_file = false;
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
  const int nlocal = atom->nlocal;
  const double dth = 0.5 * dtv;

  for (int i = 0; i < nlocal; i++) {
    rho[i] += dth * drho[i];
    for (int k = 0; k < 6; k++) S[i][k] += dth * dS[i][k];
    if (!(mask[i] & groupbit)) continue;
    const double dtfm = dtf / (rmass ? rmass[i] : mass[type[i]]);
    for (int k = 0; k < 3; k++) {
      v[i][k] += dtfm * f[i][k];
      x[i][k] += dtv * v[i][k];
      vest[i][k] = v[i][k] + dtfm * f[i][k];
    }
  }
  dt_predict = dth;
}

// Atoms outside the group were moved (or not) by other fixes: their velocity
// at the force evaluation is the one those fixes set.
void FixSSPH::post_integrate()
{
  if (igroup == 0) return;
  double **v = atom->v;
  int *mask = atom->mask;
  for (int i = 0; i < atom->nlocal; i++)
    if (!(mask[i] & groupbit))
      for (int k = 0; k < 3; k++) vest[i][k] = v[i][k];
}

void FixSSPH::post_force(int)
{
  double **f = atom->f;
  for (int i = 0; i < atom->nlocal; i++)
    for (int k = 0; k < 3; k++) fsave[i][k] = f[i][k];
}

void FixSSPH::final_integrate()
{
  double **v = atom->v;
  double **f = atom->f;
  double *rmass = atom->rmass;
  double *mass = atom->mass;
  int *type = atom->type;
  int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  const double dth = 0.5 * dtv;

  for (int i = 0; i < nlocal; i++) {
    if (mask[i] & groupbit) {
      const double dtfm = dtf / (rmass ? rmass[i] : mass[type[i]]);
      for (int k = 0; k < 3; k++) v[i][k] += dtfm * f[i][k];
    }
    rho[i] += dth * drho_new[i];
    for (int k = 0; k < 6; k++) S[i][k] += dth * dS_new[i][k];
    drho[i] = drho_new[i];
    for (int k = 0; k < 6; k++) dS[i][k] = dS_new[i][k];
    for (int k = 0; k < 3; k++) vsave[i][k] = v[i][k];
    saved[i] = 1;
  }
}

/* ---------------------------------------------------------------------- */

void FixSSPH::grow_arrays(int nmax)
{
  memory->grow(rho, nmax, "ssph:rho");
  memory->grow(S, nmax, 6, "ssph:S");
  memory->grow(drho, nmax, "ssph:drho");
  memory->grow(dS, nmax, 6, "ssph:dS");
  memory->grow(vest, nmax, 3, "ssph:vest");
  memory->grow(fsave, nmax, 3, "ssph:fsave");
  memory->grow(vsave, nmax, 3, "ssph:vsave");
  memory->grow(saved, nmax, "ssph:saved");
  memory->grow(rho_star, nmax, "ssph:rho_star");
  memory->grow(sig, nmax, 6, "ssph:sig");
  memory->grow(pressure, nmax, "ssph:pressure");
  memory->grow(cs, nmax, "ssph:cs");
  memory->grow(cl, nmax, "ssph:cl");
  memory->grow(drho_new, nmax, "ssph:drho_new");
  memory->grow(dS_new, nmax, 6, "ssph:dS_new");
  memory->grow(nneigh, nmax, "ssph:nneigh");
  memory->grow(corrected, nmax, "ssph:corrected");
  // transient values of atoms beyond the old size stay defined
  for (int i = nmax_store; i < nmax; i++) {
    rho_star[i] = pressure[i] = cs[i] = cl[i] = drho_new[i] = 0.0;
    for (int k = 0; k < 6; k++) sig[i][k] = dS_new[i][k] = 0.0;
    nneigh[i] = corrected[i] = 0;
  }
  nmax_store = nmax;
}

void FixSSPH::copy_arrays(int i, int j, int)
{
  rho[j] = rho[i];
  drho[j] = drho[i];
  saved[j] = saved[i];
  memcpy(S[j], S[i], 6 * sizeof(double));
  memcpy(dS[j], dS[i], 6 * sizeof(double));
  memcpy(vest[j], vest[i], 3 * sizeof(double));
  memcpy(fsave[j], fsave[i], 3 * sizeof(double));
  memcpy(vsave[j], vsave[i], 3 * sizeof(double));
}

// New atoms (create_atoms, read_data after the fix): density unset (the pair
// sets rho0 of the atom's material), stress-free.
void FixSSPH::set_arrays(int i)
{
  rho[i] = 0.0;
  drho[i] = 0.0;
  saved[i] = 0;
  for (int k = 0; k < 6; k++) S[i][k] = dS[i][k] = 0.0;
  for (int k = 0; k < 3; k++) vest[i][k] = fsave[i][k] = vsave[i][k] = 0.0;
}

static int pack_state(double *buf, double rho, const double *S, double drho, const double *dS)
{
  int m = 0;
  buf[m++] = rho;
  for (int k = 0; k < 6; k++) buf[m++] = S[k];
  buf[m++] = drho;
  for (int k = 0; k < 6; k++) buf[m++] = dS[k];
  return m;
}

int FixSSPH::pack_exchange(int i, double *buf)
{
  int m = pack_state(buf, rho[i], S[i], drho[i], dS[i]);
  for (int k = 0; k < 3; k++) buf[m++] = vest[i][k];
  for (int k = 0; k < 3; k++) buf[m++] = fsave[i][k];
  for (int k = 0; k < 3; k++) buf[m++] = vsave[i][k];
  buf[m++] = saved[i];
  return m;
}

int FixSSPH::unpack_exchange(int i, double *buf)
{
  int m = 0;
  rho[i] = buf[m++];
  for (int k = 0; k < 6; k++) S[i][k] = buf[m++];
  drho[i] = buf[m++];
  for (int k = 0; k < 6; k++) dS[i][k] = buf[m++];
  for (int k = 0; k < 3; k++) vest[i][k] = buf[m++];
  for (int k = 0; k < 3; k++) fsave[i][k] = buf[m++];
  for (int k = 0; k < 3; k++) vsave[i][k] = buf[m++];
  saved[i] = static_cast<int>(buf[m++]);
  return m;
}

// restart record: count, rho, S(6), drho, dS(6), fsave(3), vsave(3), saved
int FixSSPH::pack_restart(int i, double *buf)
{
  int m = 1 + pack_state(buf + 1, rho[i], S[i], drho[i], dS[i]);
  for (int k = 0; k < 3; k++) buf[m++] = fsave[i][k];
  for (int k = 0; k < 3; k++) buf[m++] = vsave[i][k];
  buf[m++] = saved[i];
  buf[0] = m;
  return m;
}

void FixSSPH::unpack_restart(int nlocal, int nth)
{
  double **extra = atom->extra;
  int m = 0;
  for (int i = 0; i < nth; i++) m += static_cast<int>(extra[nlocal][m]);
  m++;
  rho[nlocal] = extra[nlocal][m++];
  for (int k = 0; k < 6; k++) S[nlocal][k] = extra[nlocal][m++];
  drho[nlocal] = extra[nlocal][m++];
  for (int k = 0; k < 6; k++) dS[nlocal][k] = extra[nlocal][m++];
  for (int k = 0; k < 3; k++) fsave[nlocal][k] = extra[nlocal][m++];
  for (int k = 0; k < 3; k++) vsave[nlocal][k] = extra[nlocal][m++];
  saved[nlocal] = static_cast<int>(extra[nlocal][m++]);
  restored_from_file = true;
}

int FixSSPH::maxsize_restart()
{
  return 1 + 14 + 3 + 3 + 1;
}

int FixSSPH::size_restart(int)
{
  return maxsize_restart();
}

double FixSSPH::memory_usage()
{
  return (double) atom->nmax * (14 + 9 + 1 + 6 + 4 + 7) * sizeof(double);
}
