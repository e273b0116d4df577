// SPDX-License-Identifier: GPL-2.0-only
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
#include "physics/law.h"
#include "physics/state_update.h"
#include "ssph_model.h"
#include "ssph_peratom.h"

#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace LAMMPS_NS {

// The contract between fix ssph and a stress model's face (fix ssph/vonmises;
// a new yield model, e.g. a pressure-dependent one, derives from it the same
// way): the face names its model (physics/stress_model.h), which fix ssph
// applies in the state update of each owned atom of the face's group whose
// material it acts on, after the elastic trial update and before the forces,
// in the order the faces were defined.  Its per-atom state and the tally of
// its process are fix ssph's (the rows of its law entry).
class SSPHStressFace {
 public:
  virtual const ssph::StressModel *stress_model() const = 0;
  virtual const ssph::LawEntry &stress_law() const = 0;
  virtual int stress_groupbit() const = 0;

 protected:
  ~SSPHStressFace() = default;    // deleted as the Fix it is
};

// Owns the per-atom SPH state (density, deviatoric stress), runs the step and
// integrates x, v with velocity Verlet, rho and S with the central-difference
// (leapfrog) update of explicit solid codes:
//   initial:    v(n+1/2) = v(n) + dt/2 a(n);   x(n+1) = x(n) + dt v(n+1/2)
//   pre_force:  the gradient pass (compute ssph/gradient) of the chord
//               velocities w = (x(n+1) - x(n))/dt at the midpoint
//               configuration, then each owned atom's state update
//               (physics/state_update.h): rho(n+1) = rho(n) + d (d the
//               midpoint sum's increment), S(n+1) by the Jaumann/Hooke step
//               at the midpoint density, the force stress of x(n+1)
//   force:      pair ssph, forces from sigma(n+1) at x(n+1)
//   final:      v(n+1) = v(n+1/2) + dt/2 a(n+1)
// For a linear elastic solid this is the symplectic Verlet scheme of the
// displacements, so the elastic energy does not grow at a stable step.
// x and v are integrated for the fix group only (others may be moved by
// another fix, e.g. fix move, or stay put); rho and S evolve for all SPH atoms.
class FixSSPH : public Fix {
 public:
  FixSSPH(class LAMMPS *, int, char **);
  ~FixSSPH() override;
  void post_constructor() override;
  int setmask() override;
  void init() override;
  void setup_pre_neighbor() override;
  void pre_neighbor() override;
  void setup_pre_force(int) override;
  void pre_force(int) override;
  void setup(int) override;
  void initial_integrate(int) override;
  void post_integrate() override;
  void post_force(int) override;
  void final_integrate() override;
  void reset_dt() override;
  void init_list(int, class NeighList *) override;
  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;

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
  double compute_vector(int) override;
  void write_restart(FILE *) override;
  void restart(char *) override;

  // the model of pair ssph (its scheme, plan and materials); an ERROR before a run
  const SSPHModel *model() const;
  // what compute ssph/atom can give: the named columns of the per-atom table
  // and the quantities derived from the state, each with its unit; `needs`
  // names what a scene must have for it (empty: always there)
  struct Output {
    std::string name, unit;
    std::function<double(int)> value;
    std::string needs;
  };
  std::vector<Output> outputs(const SSPHModel *m);
  // the gradient pass, created with the fix (ID gradient_id)
  std::string gradient_id;
  class ComputeSSPHGradient *gradient;
  // the neighbour-list builds of this fix's runs (pre_neighbor): which list the
  // gradient pass's pairs are of (compute ssph/gradient's Inside)
  bigint list_builds = 0;

  // the per-atom arrays below, declared once (what each is, where it travels)
  SSPHPerAtom peratom;

  // Per-atom arrays are public, as those of class Atom, for computes and tests.
  double dtv, dtf;
  // energy bookkeeping of this rank since the fix was defined (the ledger):
  // the heat from the artificial viscosity and the work done by the
  // artificial stress (pair ssph's force pass), the stress-rate work -- the
  // change of the stored shear energy S:S/(4 mu rho) over the elastic step
  // beyond the stress power S:D/rho -- and the work of each irreversible
  // process of the registry's laws (ssph::ledger_processes(): compaction and
  // tensile yield of a porous EOS, the plastic return, ...).
  // The Jaumann rate of the Cauchy stress has no exactly conserved energy
  // (the difference is S:S tr(D)/(4 mu rho) at constant mu, first order in
  // the volumetric strain); the stress-rate tally keeps the budget closed to
  // the time discretisation.  The global vector adds the state of now:
  // kinetic, elastic bulk and shear energy, and the conserved total
  // HEAT - ART - STRESS_RATE + the processes + the state (doc/fix_ssph.rst).
  // SOFTENING: the stored elastic energy a change of the moduli between runs
  // (pair_style ssph sound_speed) took out of the state, its strains kept (global).
  enum { HEAT, ART, STRESS_RATE, NFIXED };    // then the processes
  std::vector<std::string> ledger_names;     // of energy_local
  std::vector<double> energy_local;
  // the global vector: 1-based 1 heat, 2 art, 3 and 4 the first two processes,
  // 5 stress-rate work, 6 kinetic, 7 bulk, 8 shear, 9 the third process,
  // 10 total, 11 softening, 12 on the further processes (the registry's order)
  enum { V_HEAT, V_ART, V_STRESS_RATE = 4, V_KINETIC, V_BULK, V_SHEAR, V_TOTAL = 9, V_SOFTENING,
         V_FIXED };
  static int vector_place(int process);
  double softened;
  int file_version = -1;    // of the restart file read (0: before 1.0.0), -1: none
  static std::string version_name(int number);
  // the factor of the materials' moduli the state's stresses were made with
  // (sound_speed^2 of pair ssph; 1 at the fix's creation; kept in restart files)
  double stiffness;
  // largest strain rate |eps_dot| (Frobenius) of the last update on this rank, and its atom
  double strain_rate_max;
  tagint strain_rate_tag;

  // persistent state (exchanged, written to restart files)
  double *rho;         // density (continuity equation)
  double **S;          // deviatoric stress: xx yy zz xy xz yz
  double **eos;        // history of the equation of state: as wide as the scene's widest law's
  // specific internal energy e, only while a material's EOS has it (physics/eos.h):
  // e' = e + the work of its stress + its heat (physics/state_update.h)
  double *energy;
  // the heat of the viscous forces owed to each atom of such a scene, taken into
  // e at the next state update: of the force of x(n+1) paired with v(n+1/2)
  // and v(n+3/2) over the two half steps dt' and dt'' of its kicks (the heat
  // tally's trapezoid), each pair's half to each atom and the atom's own force
  // with its change of velocity,
  //   (dt'/2 + dt''/2) h_i + (dt''/2) fd_i . (v_i(n+1/2) - v_i(n+3/2)),  h_i = sum_j q_ij/2,
  // which is Galilean invariant and sums to the heat tally's increment: dt'/2
  // h_i at the force, the rest at the next step's move, from heat_kept
  double *heat_due;
  double *heat_kept;    // h_i + fd_i . v_i(n+1/2) of the last force (a power)
  double **fsave;      // force of the last step, restored at setup for exact continuation
  double **vsave;      // velocity when fsave was taken; restore only if unchanged
  double **fdsave;     // the viscous (0..2) and artificial-stress (3..5) parts of fsave
  bool fdsave_live = false;    // fdsave may be non-zero: its work joins the next step's tally
  int *saved;          // 1 if fsave/vsave hold valid data
  // the work of each process of the ledger per atom (energy), only while a
  // law of the scene has it; the state of each stress model of the registry,
  // only while a face of it is defined
  std::vector<double *> work;
  // the per-atom work of a process of the ledger; nullptr where the scene has none
  const double *work_of(const std::string &process) const;
  // atom i's work w of a process read from another style's restart record (fix
  // ssph/vonmises's of SSPH 1.0.0): joins its per-atom work and the tally
  void take_work(const std::string &process, int i, double w);
  std::vector<double **> model_state;
  // per step (exchanged: they live from post_integrate to the force evaluation)
  double **v_chord;    // chord velocity of the step, the gradient pass's: (x(n+1) - x(n))/dt, v at setup
  double **half_move;    // half the displacement of the step, (x(n+1) - x(n))/2
  // owned only, set at the end of a step
  double **xprev;
  // the state update's results for the owned atoms (the force pass reads them)
  double **fstress;    // force stress (Q S R - p I)/rho^2, row-major 3x3 (physics/correction.h)
  // p (travels with the atom while an EOS keeps history: the next step's work reads it)
  double *pressure;
  double *cs;      // bulk sound speed
  double *cl;      // longitudinal (P-wave) speed, for the time step
  double *drho;    // d rho/dt and dS/dt of the last update (output)
  double **dS;
  // tr Q of the correction (physics/correction.h): dim = fully corrected, 0 = none
  double *correction_rank;
  double *power;    // stress power V sigma:L of the last update (energy/time)
  double **R;       // artificial stress (xx yy zz xy xz yz), only with it (else nullptr)
  double **Rf;      // its force form, row-major 3x3

 private:
  class PairSSPH *pair;
  // the stress models' faces and, per material, the stages that may act on
  // its atoms: (its face, nullptr for the material's own model (fracture); the
  // model; the group it acts on; its model's state row; the ledger index of its process)
  struct Stage {
    const SSPHStressFace *face;
    const ssph::StressModel *model;
    int groupbit, state, tally;
  };
  std::vector<std::vector<Stage>> stages_of;
  std::vector<double> population_of, volume_of;    // atoms of each material and their volume (the flaws)
  // the damage D of owned atom i of material k of the model (its chain's; 0 without damage)
  double damage_of(int i, int k) const;
  // the non-local stage of each material (-1: none) and the largest radius;
  // the list of pairs within it (a full list of its own) and, for owned and
  // ghost atoms, the local value each averages and its volume m/rho
  std::vector<int> nonlocal_stage_of;
  double nonlocal_cut = 0.0;
  class NeighList *nonlocal_list = nullptr;
  std::vector<double> nonlocal_value;
  void average_nonlocal(double dt);
  std::vector<std::pair<class Fix *, SSPHStressFace *>> faces;
  std::vector<std::string> faces_of_laws;    // the faces' laws (the scene's layout)
  bool warned_plastic, warned_skin, warned_rebuild;    // each WARNING once
  int rebuilds_in_row;                                 // steps in a row with new neighbour lists
  // the restart file's layouts (per atom, and the laws of the materials),
  // until the first init compares them with the scene
  std::vector<SSPHPerAtom::Entry> file_layout;
  std::string file_laws;
  // a file of 1.0.0 (its records name no layout): whether this rank's atoms had the EOS
  // history, and which works of the ledger other styles' records handed over (take_work)
  bool legacy_file = false, legacy_history = false;
  std::vector<int> legacy_taken;
  static std::vector<SSPHPerAtom::Entry> layout_of_1_0_0(bool history);
  // what a thread's share of the state update adds up
  struct Tally {
    std::vector<double> energy;
    double max_strain_rate = 0.0;    // largest strain rate, and its atom
    tagint max_strain_rate_atom = 0;
    int invalid = -1;    // the first atom whose state is not valid
    const char *invalid_what = "";
    double invalid_value = 0.0;
    void add(const Tally &o);
  };
  void step(double dt);
  void update_atoms(int from, int to, double dt, Tally &tally);
  void choose_state();
  std::string scene_laws() const;
  void warn_scene();
  void state_energies(double *);
  void change_stiffness(double to);
  // the guard: stops the run at the step a state turns non-finite (or a density
  // non-positive), with an ERROR naming the atom, the step and the quantity
  [[noreturn]] void stop_invalid(int i, const char *quantity, double value);
};

}    // namespace LAMMPS_NS

#endif
#endif
