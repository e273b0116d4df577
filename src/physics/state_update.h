// SPDX-License-Identifier: GPL-2.0-only
// The state update of one SPH particle over a step, free of LAMMPS: from the
// sums of the gradient pass to the new density, deviatoric stress, pressure,
// signal speeds, the force stress of the momentum equation and the energy of
// the step.  In order:
//   continuity    rho' = rho - dt tr(rho G)           (uncorrected divergence; positive;
//                 whole: rho' = rho exp(-dt tr(Q G R)), the corrected one)
//   EOS           p, c at rho' (a porous EOS may move its history), and the
//                 irreversible work of the step (of its law's process); an
//                 EOS of the internal energy e: the energy step below, its
//                 pressure that of (rho', e') predicted with the trial stress
//   correction    L = G (off), G C (rates: all or nothing), Q G R (consistent,
//                 angular) with the operator of physics/correction.h
//   Jaumann       S' = Hooke/Jaumann step (physics/hooke.h)
//   chain         the stress models of the atom's chain, in order (physics/stress_model.h)
//   energy        the stress-rate work: the change of the stored shear energy
//                 and the plastic work less the stress power of the step
//   energy        (an EOS of e) e' = e + q/m + P dt + the trapezoid of
//                 p_F/rho^2 over the density change, implicit in p(rho', e'):
//                 q the heat the fix hands over (its viscous forces' work),
//                 P dt the trapezoid of the stress power S:D/rho of the step
//                 (the stress-rate tally's), p_F the pressure the forces feel;
//                 the work the forces do in the discrete scheme, so that the
//                 kinetic and internal energy are conserved to second order
//   force stress  F = (Q S R - p I)/rho'^2 with (Q, R) of x(n+1) (whole:
//                 Q (S - p I) R/rho'^2), and the artificial stress R; with
//                 damage D of the chain, (1 - D) S and p_D for S and p
//                 (physics/stress_model.h), in the stress power and the
//                 energies as well
// G and B carry the weight 1/rho_i (weights m_j/rho_i instead of the paper's
// m_j/rho_j, the same to first order), of the midpoint density (rho + rho')/2
// in the rates and of rho' in the force's moment matrix: the continuity
// equation is then the exact partner of the momentum equation, over a step
// to third order, and in the corrected L the weight cancels.
#pragma once

#include "material.h"
#include "scheme.h"
#include "stress_model.h"

namespace ssph {

// one atom's input: its material, mass, the sums and moments of the gradient
// pass (one row each, Plan's columns), and its state at the start of the step
struct AtomStep {
  const Material *mat;
  double mass;
  const double *sums;
  const double *moments;       // nullptr unless the plan sums moments
  double rho;                  // density the sums were taken with
  double pressure;             // pressure of the last step (the trapezoid of the irreversible work)
  const double *S;             // deviatoric stress, xx yy zz xy xz yz
  double *eos;                 // history of the EOS: updated in place
  const StressStage *chain;    // the stress models acting on the atom, in order
  int chain_length;            // (0: elastic)
  long long id;                // the atom's ID, the atoms of its material and their volume (its flaws)
  double population, material_volume;
  double energy = 0.0;         // specific internal energy e (an EOS of e; else unused)
  double heat = 0.0;           // heat handed over to the atom for this step (energy; an EOS of e)
};

// what the update gives; invalid names the first non-finite (or non-positive
// density) quantity, nullptr when the state is valid
struct AtomUpdate {
  double rho, drho, p, cs, cl, correction_rank, power, strain_rate;
  double S[6], dS[6];
  double F[9];           // force stress, row-major
  double R[6], Rf[9];    // artificial stress (symmetric) and its force form (only with it)
  double work_eos;        // irreversible work of the EOS's process of the step (energy)
  int eos_process;     // that process (an index of its law's processes), Eos::NONE: none
  double work_stress_rate;
  double work_stage[max_stress_stages];    // work of each stage of the chain's process
  double damage;    // D of the chain after the step (0: none)
  double energy;    // e after the step (an EOS of e; else 0)
  double stress_work;    // the trapezoid stress power of the deviator over the step, per unit mass
  const char *invalid;
  double invalid_value;
};

// The update of one atom over dt (dt = 0: the rates of the state as it is, the
// set-up of a run; nothing advanced), compiled for a scheme's correction and
// artificial stress: update_for chooses it once, at init.
using AtomUpdater = void (*)(const Scheme &scheme, const Plan &plan, int dim, double dt, const AtomStep &in,
                             AtomUpdate &out);
AtomUpdater update_for(const Scheme &scheme, const Plan &plan);

inline void update_atom(const Scheme &scheme, const Plan &plan, int dim, double dt, const AtomStep &in,
                        AtomUpdate &out)
{
  update_for(scheme, plan)(scheme, plan, dim, dt, in, out);
}

}    // namespace ssph
