// von Mises plasticity: the deviatoric stress is scaled back, S -> f S, with
// J2 = 1/2 S:S and the yield stress Y.
//   BENZ   (the paper, after Benz 1995; miluphcuda):  f = min(Y^2 / (3 J2), 1)
//   RADIAL (exact radial return to the yield surface): f = min(Y / sqrt(3 J2), 1)
// After RADIAL, sqrt(3 J2) = Y exactly on yielding.  BENZ scales by the square
// of that ratio, so it returns *inside* the surface: an overshoot by a factor
// (1 + e) leaves sqrt(3 J2) = Y / (1 + e), an undershoot of about e.  Both
// never leave S outside the surface; for the small overshoots of one time
// step (e << 1) they differ by O(e) Y per yielding step.
#pragma once

#include <algorithm>
#include <cmath>

namespace ssph {

enum class VonMisesForm { BENZ, RADIAL };

// S stored as xx yy zz xy xz yz; returns J2 = 1/2 S:S
inline double second_invariant(const double *s)
{
  return 0.5 * (s[0] * s[0] + s[1] * s[1] + s[2] * s[2]) + s[3] * s[3] + s[4] * s[4] + s[5] * s[5];
}

inline double von_mises_factor(VonMisesForm form, double J2, double Y)
{
  if (!(J2 > 0.0)) return 1.0;
  if (!(Y > 0.0)) return 0.0;    // no strength left: the deviatoric stress vanishes
  const double y2 = Y * Y, j3 = 3.0 * J2;
  if (j3 <= y2) return 1.0;
  return form == VonMisesForm::BENZ ? y2 / j3 : Y / std::sqrt(j3);
}

}    // namespace ssph
