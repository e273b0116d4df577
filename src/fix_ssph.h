/* -*- c++ -*- ----------------------------------------------------------
   SSPH plugin: solid-body SPH for porous agglomerates (Schaefer et al. 2007)
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(ssph,FixSSPH);
// clang-format on
#else

#ifndef LMP_FIX_SSPH_H
#define LMP_FIX_SSPH_H

#include "fix.h"

namespace LAMMPS_NS {

// Owns the per-atom SPH state (density, deviatoric stress, their rates) and
// integrates x, v, rho and S with a velocity-Verlet (kick-drift-kick) scheme:
//   initial: v += dt/2 a;  x += dt v;  rho += dt/2 drho;  S += dt/2 dS;
//            vest = v + dt/2 a (predicted v at the force evaluation);
//   force:   the pair uses the predicted rho* = rho + dt/2 drho, S* likewise;
//   final:   v += dt/2 a';  rho += dt/2 drho';  S += dt/2 dS'.
// x and v are integrated for the atoms of the fix group only (others may be
// moved by another fix, e.g. fix move, or stay put as a boundary); rho and S
// evolve for every SPH atom.
class FixSSPH : public Fix {
  friend class PairSSPH;
  friend class ComputeSSPHAtom;

 public:
  FixSSPH(class LAMMPS *, int, char **);
  ~FixSSPH() override;
  int setmask() override;
  void init() override;
  void setup_pre_force(int) override;
  void pre_force(int) override {}
  void setup(int) override;
  void initial_integrate(int) override;
  void post_force(int) override;
  void final_integrate() override;
  void reset_dt() override;

  void grow_arrays(int) override;
  void copy_arrays(int, int, int) override;
  void set_arrays(int) override;
  int pack_exchange(int, double *) override;
  int unpack_exchange(int, double *) override;
  int pack_restart(int, double *) override;
  void unpack_restart(int, int) override;
  int size_restart(int) override;
  int maxsize_restart() override;
  double memory_usage() override;

  // number of atoms whose correction tensor fell back to the identity (last step)
  int nfallback() const { return nfallback_local; }

  void post_integrate() override;

  // Per-atom arrays are public, as those of class Atom, for computes and tests.
  double dtv, dtf;
  double dt_predict;    // rho* = rho + dt_predict * drho at the force evaluation
  int nmax_store;
  bool restored_from_file;
  bool derivs_valid;    // drho/dS/f of the last step can be carried over

  // persistent per-atom state (exchanged, written to restart files)
  double *rho;       // density (continuity equation)
  double **S;        // deviatoric stress: xx yy zz xy xz yz
  double *drho;      // drho/dt of the last force evaluation
  double **dS;       // dS/dt of the last force evaluation
  double **vest;     // predicted velocity used by the force evaluation
  double **fsave;    // force of the last step, restored at setup for exact continuation
  double **vsave;    // velocity when fsave was taken; restore only if unchanged
  int *saved;        // 1 if fsave/vsave hold valid data

  // transient per-atom data filled by the pair style (owned + ghost)
  double *rho_star;     // predicted density at the force evaluation
  double **sig;         // sigma/rho^2 at the force evaluation: xx yy zz xy xz yz
  double *pressure;     // p at the force evaluation
  double *cs;           // bulk sound speed
  double *cl;           // longitudinal (P-wave) speed, for the time step
  double *drho_new;     // rates of this force evaluation
  double **dS_new;
  int *nneigh;          // neighbours within the kernel support
  int *corrected;       // 1 if the correction tensor was applied
  int nfallback_local;

  int ncomm_exchange() const { return 1 + 6 + 1 + 6 + 3 + 3 + 3 + 1; }
};

}    // namespace LAMMPS_NS

#endif
#endif
