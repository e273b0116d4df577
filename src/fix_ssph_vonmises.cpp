/* ----------------------------------------------------------------------
   SSPH plugin: fix ssph/vonmises
     fix ID group ssph/vonmises [form benz|radial]
------------------------------------------------------------------------- */

#include "fix_ssph_vonmises.h"

#include "atom.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "modify.h"

#include <cstring>

using namespace LAMMPS_NS;

FixSSPHVonMises::FixSSPHVonMises(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), form(ssph::VonMisesForm::BENZ), factor(nullptr), wplastic(nullptr)
{
  int iarg = 3;
  while (iarg < narg) {
    const std::string key = arg[iarg];
    if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "fix ssph/vonmises " + key, error);
    if (key == "form") {
      const std::string f = arg[iarg + 1];
      if (f == "benz") form = ssph::VonMisesForm::BENZ;
      else if (f == "radial") form = ssph::VonMisesForm::RADIAL;
      else error->all(FLERR, iarg + 1, "Unknown fix ssph/vonmises form {} (benz, radial)", f);
    } else {
      error->all(FLERR, iarg, "Unknown fix ssph/vonmises keyword {}", key);
    }
    iarg += 2;
  }
  restart_peratom = 1;
  create_attribute = 1;
  grow_arrays(atom->nmax);
  atom->add_callback(Atom::GROW);
  atom->add_callback(Atom::RESTART);
  for (int i = 0; i < atom->nlocal; i++) set_arrays(i);
}

FixSSPHVonMises::~FixSSPHVonMises()
{
  atom->delete_callback(id, Atom::GROW);
  atom->delete_callback(id, Atom::RESTART);
  memory->destroy(factor);
  memory->destroy(wplastic);
}

void FixSSPHVonMises::init()
{
  if (modify->get_fix_by_style("^ssph/vonmises$").size() > 1)
    error->all(FLERR, Error::NOLASTLINE, "There must be only one fix ssph/vonmises");
  if (!force->pair || !force->pair_match("^ssph", 0))
    error->all(FLERR, Error::NOLASTLINE, "Fix ssph/vonmises requires pair style ssph");
}

void FixSSPHVonMises::grow_arrays(int nmax)
{
  memory->grow(factor, nmax, "ssph/vonmises:factor");
  memory->grow(wplastic, nmax, "ssph/vonmises:wplastic");
}

void FixSSPHVonMises::copy_arrays(int i, int j, int)
{
  factor[j] = factor[i];
  wplastic[j] = wplastic[i];
}

void FixSSPHVonMises::set_arrays(int i)
{
  factor[i] = 1.0;
  wplastic[i] = 0.0;
}

int FixSSPHVonMises::pack_exchange(int i, double *buf)
{
  buf[0] = factor[i];
  buf[1] = wplastic[i];
  return 2;
}

int FixSSPHVonMises::unpack_exchange(int i, double *buf)
{
  factor[i] = buf[0];
  wplastic[i] = buf[1];
  return 2;
}

int FixSSPHVonMises::pack_restart(int i, double *buf)
{
  buf[0] = 2;
  buf[1] = wplastic[i];
  return 2;
}

void FixSSPHVonMises::unpack_restart(int nlocal, int nth)
{
  double **extra = atom->extra;
  int m = 0;
  for (int i = 0; i < nth; i++) m += static_cast<int>(extra[nlocal][m]);
  wplastic[nlocal] = extra[nlocal][m + 1];
  factor[nlocal] = 1.0;
}

double FixSSPHVonMises::memory_usage()
{
  return (double) atom->nmax * 2 * sizeof(double);
}
