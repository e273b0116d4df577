// SPDX-License-Identifier: GPL-2.0-only
// The growth of tensile damage from explicit flaws (Benz & Asphaug 1995,
// Comput. Phys. Commun. 87, 253): a particle's flaws (physics/flaws.h) are
// activated where its tensile strain passes their thresholds, and its damage
// D grows as the cube of the cracks' length across it, summed over its n_a
// active flaws (as miluphcuda and SWIFT do),
//   d(D^(1/3))/dt = n_a c_g/R_s,
// with the crack speed c_g and the particle's size R_s, and D^(1/3) never
// above (n_a/n)^(1/3) of its n flaws (a particle fails whole only when every
// flaw is active).  doc/fracture.md derives what this gives for a bar under a
// constant strain rate.  One step: the strain runs linearly from the step's
// start to its end, each flaw activates where it passes the flaw's threshold
// within the step, and D^(1/3) grows piecewise linearly between activations,
// capped on each piece -- exact for a strain linear in time, so D(t) is a
// second-order sample of the continuous law (an activation at the step's end
// would make it first order).
#pragma once

#include "flaws.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace ssph {

// a particle's damage state (its history)
struct DamageState {
  double root = 0.0;          // D^(1/3)
  int active = 0;             // n_a, flaws activated
  double lambda_next = 0.0;   // Lambda of the next flaw to activate (k V eps^m units)
};

// the particle's flaws: its atom ID and the material's seed, k V (k the
// Weibull constant per unit volume, V its volume), m, and its count n
struct FlawSet {
  std::uint64_t seed;
  std::int64_t id;
  double kV, m;
  int count;
};

// the state of a new particle: no damage, its first flaw next
inline DamageState damage_start(const FlawSet &f)
{
  DamageState s;
  s.lambda_next = flaw_exponential(f.seed, f.id, 1);
  return s;
}

// one step of length dt with the tensile strain running linearly from eps_old
// to eps, and the growth rate c_g/R_s per active flaw: returns the new D
inline double damage_step(const FlawSet &f, double eps_old, double eps, double rate, double dt, DamageState &s)
{
  double done = 0.0;    // the fraction of the step D^(1/3) has grown over
  auto grow = [&](double until) {
    if (s.active > 0)
      s.root = std::min(std::cbrt(static_cast<double>(s.active) / f.count),
                        s.root + (until - done) * dt * s.active * rate);
    done = until;
  };
  // the flaws the strain passes, k V eps^m > Lambda_j, each where in the step it
  // does (a strain the step starts above: at its start)
  const double top = std::max(eps_old, eps);
  const double lambda = top > 0.0 ? f.kV * std::pow(top, f.m) : 0.0;
  while (s.active < f.count && lambda > s.lambda_next) {
    const double threshold = std::pow(s.lambda_next / f.kV, 1.0 / f.m);
    const double when = eps_old >= threshold ? done : (threshold - eps_old) / (eps - eps_old);
    grow(std::min(1.0, std::max(done, when)));
    s.active++;
    s.lambda_next += flaw_exponential(f.seed, f.id, s.active + 1);
  }
  grow(1.0);
  return s.root * s.root * s.root;
}

}    // namespace ssph
