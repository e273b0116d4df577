// SPDX-License-Identifier: GPL-2.0-only
/* -*- c++ -*- ----------------------------------------------------------
   SSPH plugin: solid-body SPH for porous agglomerates (Schaefer et al. 2007)
------------------------------------------------------------------------- */

#ifdef PAIR_CLASS
// clang-format off
PairStyle(ssph,PairSSPH);
// clang-format on
#else

#ifndef LMP_PAIR_SSPH_H
#define LMP_PAIR_SSPH_H

#include "compute_ssph_gradient.h"
#include "pair.h"
#include "ssph_model.h"
#include "ssph_pairs.h"
#include "ssph_threads.h"

#include <string>
#include <vector>

namespace LAMMPS_NS {

// The input (pair_style keywords, pair_coeff materials) and the model built
// from it at init (SSPHModel), and the force pass: the momentum equation from
// the force stress, the artificial viscosity and stress, of the state fix ssph
// updated in its pre_force.  It reads the fix's state and writes only forces,
// the virial and its own tallies.
class PairSSPH : public Pair {
 public:
  PairSSPH(class LAMMPS *);
  ~PairSSPH() override;
  void compute(int, int) override;
  void settings(int, char **) override;
  void coeff(int, char **) override;
  void init_style() override;
  double init_one(int, int) override;
  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;
  void *extract(const char *, int &) override;
  double memory_usage() override;

  // the model of the run; nullptr before the first init
  const SSPHModel *model() const { return model_ready ? &model_ : nullptr; }
  // whether the last force pass took the gradient pass's pairs (correction angular)
  bool took_inside() const { return inside_pairs != nullptr; }
  // of the last force pass on this rank: the heat power of the viscosity,
  // sum m_i m_j Pi_ij w_ij . grad_i W >= 0, and the power of the artificial
  // stress forces, sum f_ij . w_ij (fix ssph adds them over the step)
  double heat_power, art_power;
  // per atom, of the last force pass: the viscous force (0..2) and the
  // artificial stress's force (3..5), owned atoms complete (reverse
  // communicated); nullptr without viscosity and artificial stress.  fix ssph
  // pairs them with the next step's velocity (the trapezoid of its heat tally).
  // Where a material has the internal energy (ndiss = 7): the atom's share of
  // the viscous heat power, half of each of its pairs' (6)
  double **fdiss;
  int ndiss = 6;
  int pack_reverse_comm(int, int, double *) override;
  void unpack_reverse_comm(int, int *, double *) override;

 protected:
  SSPHModel model_;
  bool model_ready;
  std::string matfile;
  SSPHModelInput input;    // the keywords and pair_coeff's materials, built into model_ at init

  class FixSSPH *fix;
  bool warned_courant, warned_slow;
  bool announced;    // the scheme's line is printed at the first init after pair_style
  // time-step limit of the last force pass (this rank): the smallest
  // h / (c_L + approach speed) over pairs and atoms, and its atom (ID)
  double dt_cfl;
  tagint dt_cfl_tag;

  // per-atom records of the force pass (owned + ghost), so that what the pass
  // reads of a neighbour lies together: x, m, w, rho, cs, cl and the force
  // stress F (force_components values); the artificial stress's force form
  // (9 values, read only in its own branch) in a record of its own
  enum { REC_X = 0, REC_M = 3, REC_W = 4, REC_RHO = 7, REC_CS = 8, REC_CL = 9, REC_F = 10 };
  int nmax;
  double *force_rec, *force_rec_art;
  int stride;    // values per record
  // the columns the forward communication sends: [comm_first, comm_last), from rho
  // (cl without viscosity) to the end of F, then the artificial stress's record
  int comm_first, comm_last;
  void pack_records(int from, int to, bool owned);

  // threads: their own forces and per-atom virial, reduced after the pass
  SSPHThreads::Copies thread_f, thread_vatom, thread_fdiss;
  int nmax_fdiss = 0;
  std::vector<SSPHPairs> pairs;
  std::vector<int> shares;    // the threads' shares of the list (fit_pairs)
  // correction angular: the gradient pass's pairs inside the support at x(n+1), when its last
  // pass is of this step and list and not yet taken (else nullptr: the pass tests the list)
  const ComputeSSPHGradient::Inside *inside_pairs = nullptr;
  const ComputeSSPHGradient *inside_from = nullptr;
  bigint inside_taken = 0;    // the pass of inside_from whose pairs were taken last
  struct Tally {
    double dtmin, heat = 0.0, art_power = 0.0;
    tagint dttag = 0;
    double virial[6] = {0, 0, 0, 0, 0, 0};
  };

  void allocate();
  void check_courant();
  void check_slow_step();
  template <int NEWTON>
  void force_pass_of_plan(int iifrom, int iito, double **f, double **va, double **fd, Tally &);
  template <int NEWTON, int AV>
  void force_pass_of_stress(int iifrom, int iito, double **f, double **va, double **fd, Tally &);
  template <int NEWTON, int AV, int ART, int NF>
  void force_pass(int iifrom, int iito, double **f, double **va, double **fd, Tally &);
  // atom i of the force pass: its record's values, in registers across its pairs
  template <int NF> struct ForceAtom {
    int type;
    double w[3], m, cs, cl, rho;
    double F[NF], R[9];
  };
  template <int NEWTON, int AV, int ART, int NF>
  void pair_forces(const ForceAtom<NF> &a, SSPHPairs &p, int n);
  template <int NEWTON, int AV, int ART>
  double sum_pair_forces(int i, SSPHPairs &p, int n, double **f, double **va, double **fd, Tally &tally,
                         double &heat, double &art_pow);
};

}    // namespace LAMMPS_NS

#endif
#endif
