// SPDX-License-Identifier: GPL-2.0-only
// The numerical scheme of a run (pair_style ssph's keywords) and the plan of
// its passes, decided once at init from the scheme and the materials; every
// pass and the state update read the plan instead of testing options.
#pragma once

#include "viscosity.h"

#include <string>

namespace ssph {

// correction of the gradient (doc/pair_ssph.rst): OFF the standard SPH
// gradient; RATES the paper's (strain and rotation rates only, all or
// nothing); CONSISTENT one tapered operator (Q, R) in the deviatoric rates (of
// the midpoint configuration) and force (of the force configuration: the force
// is the adjoint of the rates over a step); ANGULAR as CONSISTENT, with the
// torque-free operator; WHOLE angular's operator on the whole stress (the
// pressure too) and the corrected divergence in the continuity equation
enum class Correction { OFF, RATES, CONSISTENT, ANGULAR, WHOLE };

inline const char *const correction_names[] = {"off", "rates", "consistent", "angular", "whole"};
inline const char *name(Correction c)
{
  return correction_names[static_cast<int>(c)];
}
// the mode of a keyword's value; false if none has that name
inline bool parse(const std::string &word, Correction &c)
{
  for (int k = 0; k < 5; k++)
    if (word == correction_names[k]) {
      c = static_cast<Correction>(k);
      return true;
    }
  return false;
}

struct Scheme {
  Correction correction = Correction::ANGULAR;
  double correction_limit = 5.0;    // the floor 1/limit of B's eigenvalues
  ViscosityMode viscosity = ViscosityMode::SWITCHED;
  // artificial stress (Monaghan 2000, J. Comput. Phys. 159, 290): off unless eps > 0
  double as_eps = 0.0, as_dp = 0.0;
  int as_n = 4;
  // reduced sound speed: the materials' elastic moduli times sound_speed^2, so
  // that every elastic wave runs sound_speed times as fast and the time-step
  // limit grows by its inverse (a speed-for-accuracy option, doc/trade.md)
  double sound_speed = 1.0;
};

// What the gradient pass sums per atom (weights m_j), in one row of the sums:
//   G  = sum_j m_j (w_j - w_i) (x) grad_i W_ij      columns 0..8 (row-major)
//   B  = sum_j m_j (x_j - x_i) (x) grad_i W_ij      9..14 (xx yy zz xy xz yz)
// and the neighbours within the support in an array of their own (beside the
// sums' vector stores a count in their row would wait for them); with
// correction consistent, angular and whole, in one row of the moments (a loop
// of its own over the pairs of the force configuration: an array of its own):
//   Bf = B at the force configuration x(n+1)        0..5 (the operator of the force)
//   Ba = Bf with the artificial stress's weights    6..11 (angular and whole, with the artificial stress)
// SUM_DIV sums only tr G (in column 0): a fluid scene needs the divergence alone.
struct Plan {
  enum Sums { SUM_DIV, SUM_G, SUM_GB, SUM_GBF } sums = SUM_GB;
  enum Column { G = 0, B = 9, WIDTH = 16, BF = 0, BA = 6 };
  bool strength = true;        // a material of the scene has a shear modulus
  bool artificial = false;     // artificial stress on
  bool art_moments = false;    // the artificial stress's own moment matrix Ba (angular)
  bool viscosity = true;       // the force pass reads the neighbours' rho and cs
  bool damage = false;         // a material of the scene has a fracture model (its state update scales by 1 - D)
  bool internal_energy = false;    // a material's EOS has the internal energy (its atoms take their heat)
  int force_components = 9;    // force stress per atom: 1 (p I), 6 (symmetric), 9

  // values per row of the moments (0: none); of the sums, those the pass sums
  int moments() const { return sums == SUM_GBF ? (art_moments ? 12 : 6) : 0; }
  int summed() const { return sums == SUM_DIV ? 1 : (sums == SUM_G ? 9 : 15); }
  // what the reverse communication sends per atom: the summed columns, nn, the moments
  int reverse_values() const { return summed() + 1 + moments(); }
};

inline Plan make_plan(const Scheme &s, bool strength)
{
  Plan p;
  p.strength = strength;
  if (s.correction == Correction::WHOLE)
    p.sums = Plan::SUM_GBF;
  else if (!strength)
    p.sums = Plan::SUM_DIV;
  else if (s.correction == Correction::OFF)
    p.sums = Plan::SUM_G;
  else if (s.correction == Correction::ANGULAR || s.correction == Correction::CONSISTENT)
    p.sums = Plan::SUM_GBF;
  else
    p.sums = Plan::SUM_GB;
  p.artificial = s.as_eps > 0.0;
  // (a fluid under angular sums no moments: its isotropic R needs none)
  p.art_moments = p.artificial && p.sums == Plan::SUM_GBF &&
      (s.correction == Correction::ANGULAR || s.correction == Correction::WHOLE);
  p.viscosity = s.viscosity != ViscosityMode::OFF;
  // the force stress is p I without strength, symmetric unless a correction acts on it
  if (!strength && s.correction != Correction::WHOLE)
    p.force_components = 1;
  else if (s.correction == Correction::OFF || s.correction == Correction::RATES)
    p.force_components = 6;
  else
    p.force_components = 9;
  if (p.artificial) p.force_components = 9;
  return p;
}

}    // namespace ssph
