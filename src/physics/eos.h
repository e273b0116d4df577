// SPDX-License-Identifier: GPL-2.0-only
// The interfaces of the laws a material is made of (physics/law.h registers
// them): an equation of state, and a strength curve for the plastic return of
// the stress chain.  Per-particle history of an EOS (e.g. the reference
// density rho0' of a porous law) lives in `state`, as many values as its law
// entry's history, stored by fix ssph.
#pragma once

#include <cmath>

namespace ssph {

class Eos {
 public:
  virtual ~Eos() = default;
  // Initial history for a particle at the reference density.
  virtual void init_state(double * /*state*/) const {}
  // Pressure p and bulk sound speed c at density rho.  May update `state`.
  // (An EOS of the internal energy: of the matter at e = 0.)
  virtual void evaluate(double rho, double *state, double &p, double &c) const = 0;
  // whether p depends on the specific internal energy e (the atoms carry it)
  virtual bool internal_energy() const { return false; }
  // the widest history such an EOS may carry (the state update's Newton
  // iterations evaluate it on a copy; test_registry checks the laws)
  static constexpr int max_energy_history = 8;
  // p, c and dp/de at fixed rho, at rho and e (an EOS of the internal energy;
  // the state update solves its step for e with them).  May update `state`.
  virtual void evaluate_energy(double rho, double /*e*/, double *state, double &p, double &c,
                               double &dp_de) const
  {
    evaluate(rho, state, p, c);
    dp_de = 0.0;
  }
  // The modulus of p's round-off at rho, given the speed c of evaluate_energy
  // (the energy step's Newton iterations stop at it): rho c^2, or an EOS's
  // stiffer own where it solves for its history.
  virtual double precision_modulus(double rho, const double * /*state*/, double c) const { return rho * c * c; }
  // Bulk modulus law K(rho) (for a shear modulus given as a ratio to it).
  virtual double bulk_modulus(double rho) const = 0;
  // Specific compression energy u(rho) = int_{rho0}^{rho} p/rho'^2 drho' (elastic EOS;
  // an EOS of the internal energy: of the cold matter, e = 0).
  virtual double specific_energy(double rho, const double *state) const = 0;
  // von Mises yield stress the model implies at rho (porous models); < 0: none.
  virtual double yield_strength(double /*rho*/) const { return -1.0; }
  // Value of the law's per-atom quantity k (its entry's history, then its
  // outputs) at rho with history `state`.
  virtual double output(int k, double /*rho*/, const double * /*state*/) const
  {
    return k == 0 ? rho0() : 0.0;
  }
  // reference (stress-free) density of the initial state
  virtual double rho0() const = 0;
  // Irreversible process of the last evaluation (from its history): the
  // index of one of its law entry's processes, NONE for an elastic step.
  static constexpr int NONE = -1;
  virtual int process(const double * /*state*/) const { return NONE; }
  // whether the EOS has irreversible processes (the state update tallies their work)
  virtual bool dissipative() const { return false; }
  // Bulk sound speed for the time step, given the speed c of evaluate(): the
  // fastest waves the particle can carry from this state (a porous EOS on its
  // compaction branch carries unloading waves at the elastic speed).
  virtual double signal_speed(double /*rho*/, const double * /*state*/, double c) const
  {
    return c;
  }
};

// A strength curve: the von Mises yield stress Y (the plastic return keeps
// sqrt(3 J2) <= Y) at density rho, pressure p and damage D (0 intact, 1 fully
// damaged); < 0: no limit.
class Strength {
 public:
  virtual ~Strength() = default;
  virtual double yield_stress(double rho, double p, double damage) const = 0;
};

// Irreversible work per unit mass of a step of the EOS from (rho_o, p_o,
// stored energy u_o) to (rho_n, p_n, u_n): the compression work of the step,
// the trapezoid of p/rho^2 over the density change (the pressure forces do
// this work in the discrete scheme to second order), less the change of the
// stored energy u(rho, history).
inline double irreversible_work(double rho_o, double p_o, double u_o, double rho_n, double p_n,
                                double u_n)
{
  return 0.5 * (p_o / (rho_o * rho_o) + p_n / (rho_n * rho_n)) * (rho_n - rho_o) - (u_n - u_o);
}

}    // namespace ssph
