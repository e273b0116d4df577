// SPDX-License-Identifier: GPL-2.0-only
// The stress models of the chain: after the elastic update of an atom (its
// EOS pressure and the Jaumann trial stress), each model of the chain that
// acts on the atom's material is applied in order; each may change p and S,
// keeps its per-atom state (its law entry's history) and returns the work of
// its process (its entry's one process: a tally of the ledger and a per-atom
// work).  A model that changes p accounts the work of that change itself (not
// for an EOS of the internal energy, whose p is that of the step's e).
// Damage D scales what the forces feel, not the stored state: S and p stay
// those of the intact matter, the force stress is (1 - D) S - p_D I with
// p_D = (1 - D) p in tension (p < 0), p in compression, and the stored
// energy is (1 - D) times that of the deviator and of the tension.  A model
// that raises D returns the energy that releases as its work, and names the
// part released from the bulk (tension) energy: the stress-rate tally takes
// only the shear part (physics/state_update.h).
#pragma once

#include "material.h"

namespace ssph {

// the state of an atom where the chain acts on it
struct StressPoint {
  double rho;             // density after the step
  double p;               // pressure: of the EOS at rho, or as the models before left it
  double mu;              // shear modulus at rho
  double mass;
  double *S;              // trial deviatoric stress (xx yy zz xy xz yz), changed in place
  const double *S_old;    // deviatoric stress at the start of the step
  const Material *mat;
  double rho_old, p_old;  // density and pressure at the start of the step
  const double *eos;      // the EOS history after the step
  double dt;
  long long id;           // the atom's ID
  int dim;
  double population;      // atoms of the material in the scene, and their volume sum m/rho0
  double material_volume;
  double damage;          // D: at the step's start, as the models before left it
  double released_bulk;   // of the models' work: what damage released from the tension energy
};

class StressModel {
 public:
  virtual ~StressModel() = default;
  // whether the model acts on atoms of this material
  virtual bool acts_on(const Material &mat) const = 0;
  // applies the model; `state` is the atom's row of its history; returns the
  // work of its process over the step (energy, >= 0 for a dissipative step)
  virtual double apply(StressPoint &at, double *state) const = 0;
  // the damage D its state holds (0: the model does not damage; the state
  // update asks only where the material has a fracture model)
  virtual double damage(const double * /*state*/) const { return 0.0; }
  // the moduli scaled by `ratio` between runs (pair_style ssph sound_speed):
  // the energies the state holds scale with them
  virtual void scale_moduli(double * /*state*/, double /*ratio*/) const {}
  // A non-local model (physics/nonlocal.h): the radius it averages over (0:
  // local), the local value it averages, of an atom's state after its step,
  // and the average at the step's end into the atom's state -- with its rate
  // over the step of length dt (dt = 0, a run's set-up: the value alone).
  // The fix that owns the atoms takes the average between the steps; the
  // next step runs the average linearly on at that rate (physics/laws/weibull.h).
  virtual double nonlocal_radius() const { return 0.0; }
  virtual double nonlocal_source(const Material & /*mat*/, double /*rho*/, double /*p*/, const double * /*S*/) const
  {
    return 0.0;
  }
  virtual void take_nonlocal(double * /*state*/, double /*average*/, double /*dt*/) const {}
};

// one model of an atom's chain and the atom's row of its state
struct StressStage {
  const StressModel *model;
  double *state;
};

// the longest chain of an atom
constexpr int max_stress_stages = 4;

}    // namespace ssph
