// SPDX-License-Identifier: GPL-2.0-only
// The P-alpha model of porous matter (Herrmann 1969, J. Appl. Phys. 40,
// 2490; Carroll & Holt 1972, J. Appl. Phys. 43, 1626) in the form Jutzi,
// Benz & Michel (2008, Icarus 198, 242) put into SPH: the distension
// alpha = rho_s/rho >= 1 (the matrix's density over the bulk's), the
// pressure that of the matrix EOS at rho_s = alpha rho and the same specific
// internal energy (empty pores), divided by alpha,
//   p = p_s(alpha rho, e)/alpha;
// alpha follows the quadratic crush curve while the matter compacts, from
// the elastic limit p_e to the full-compaction pressure p_s,
//   alpha_c(p) = 1 + (alpha_0 - 1) (p_s - p)^2/(p_s - p_e)^2   (p_e <= p <= p_s),
// alpha_0 below p_e and 1 from p_s on; elsewhere (below p_e, and unloading)
// alpha changes elastically,
//   d alpha/dp = alpha^2/K_0 (1 - 1/h^2),  h = 1 + (alpha - 1)(c_e - c_0)/(c_0 (alpha_e - 1)),
// with K_0 = rho_s0 c_0^2 the matrix's bulk modulus, c_0 its bulk sound speed
// and c_e the porous matter's at alpha_e, between which the sound speed of
// the porous matter is linear in alpha, c = c_0 + (alpha - 1)(c_e - c_0)/(alpha_e - 1)
// (Jutzi et al. 2008, their eqs. for h and c; the crush curve's form as
// miluphcuda, which implements their model, takes it: alpha_e in h and c,
// alpha_0 in the crush curve).
// One step from (alpha, p) to the pressure p' the state update gives:
// alpha' = max(1, min(alpha + dalpha/dp(alpha) (p' - p), alpha_c(p'))), the
// elastic step bounded by the crush curve (compaction is irreversible: a
// state below the curve unloads elastically from its own alpha).
#pragma once

#include <algorithm>
#include <cmath>

namespace ssph {

struct PAlphaParams {
  double alpha0;     // distension of the virgin matter, where the crush curve starts (at p_e)
  double alpha_e;    // distension of the elastic sound speed c_e
  double p_e, p_s;   // elastic limit and full-compaction pressure
  double c0, ce;     // the matrix's bulk sound speed and the porous matter's at alpha_e
  double K0;         // the matrix's bulk modulus rho_s0 c0^2
};

// the crush curve alpha_c(p)
inline double palpha_crush(const PAlphaParams &q, double p)
{
  if (p <= q.p_e) return q.alpha0;
  if (p >= q.p_s) return 1.0;
  const double x = (q.p_s - p) / (q.p_s - q.p_e);
  return 1.0 + (q.alpha0 - 1.0) * x * x;
}

// h(alpha) of the elastic regime: the porous matter's sound speed over the matrix's
inline double palpha_h(const PAlphaParams &q, double alpha)
{
  return q.alpha_e > 1.0 ? 1.0 + (alpha - 1.0) * (q.ce - q.c0) / (q.c0 * (q.alpha_e - 1.0)) : 1.0;
}

// d alpha/dp in the elastic regime
inline double palpha_elastic_slope(const PAlphaParams &q, double alpha)
{
  const double h = palpha_h(q, alpha);
  return alpha * alpha / q.K0 * (1.0 - 1.0 / (h * h));
}

// the sound speed of the porous matter at alpha (c0 h)
inline double palpha_sound_speed(const PAlphaParams &q, double alpha) { return q.c0 * palpha_h(q, alpha); }

// alpha after a step from (alpha, p) to p'
inline double palpha_step(const PAlphaParams &q, double alpha, double p, double p_new)
{
  const double elastic = alpha + palpha_elastic_slope(q, alpha) * (p_new - p);
  return std::max(1.0, std::min(elastic, palpha_crush(q, p_new)));
}

// The distension and pressure of a step at bulk density rho: alpha' with
// alpha' = palpha_step(alpha, p, P(alpha')), P(a) = p_s(a rho, e)/a the
// pressure at distension a (matrix(rho_s) gives p_s).  P rises with a and
// palpha_step falls with p', so g(a) = a - palpha_step(alpha, p, P(a)) rises:
// one root, between 1 and the step's value at P(1); the Illinois variant of
// regula falsi, to 1e-14 in alpha.  Returns alpha'; p_new its pressure.
template <class Matrix>
double palpha_solve(const PAlphaParams &q, double alpha, double p, double rho, const Matrix &matrix, double &p_new)
{
  auto P = [&](double a) { return matrix(a * rho) / a; };
  auto g = [&](double a, double &pa) {
    pa = P(a);
    return a - palpha_step(q, alpha, p, pa);
  };
  double p_old;    // (the state's own alpha where nothing moved it: a set-up's evaluation, bit for bit)
  if (g(alpha, p_old) == 0.0) {
    p_new = p_old;
    return alpha;
  }
  double lo = 1.0, p_lo;
  double g_lo = g(lo, p_lo);
  if (g_lo >= 0.0) {    // (fully compacted)
    p_new = p_lo;
    return 1.0;
  }
  double hi = std::max(alpha, palpha_step(q, alpha, p, p_lo)), p_hi;
  double g_hi = g(hi, p_hi);
  if (g_hi <= 0.0) {
    p_new = p_hi;
    return hi;
  }
  int side = 0;
  double a = lo, pa = p_lo;
  for (int it = 0; it < 200 && hi - lo > 1e-14 * hi; it++) {
    a = (lo * g_hi - hi * g_lo) / (g_hi - g_lo);
    const double ga = g(a, pa);
    if (ga == 0.0) break;
    if (ga < 0.0) {
      lo = a;
      g_lo = ga;
      if (side == -1) g_hi *= 0.5;
      side = -1;
    } else {
      hi = a;
      g_hi = ga;
      if (side == 1) g_lo *= 0.5;
      side = 1;
    }
  }
  p_new = pa;
  return a;
}

}    // namespace ssph
