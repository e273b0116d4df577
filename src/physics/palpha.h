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
// alpha_0 below p_e and 1 from p_s on, or, with an exponent a > 0, the
// power-law crush curve of a compressive strength Sigma = p_e (alpha_0/alpha)^a,
//   alpha_c(p) = alpha_0 (p_e/p)^(1/a)   (p_e <= p <= p_s = p_e alpha_0^a),
// a porous agglomerate's power-law strength Sigma_0 (rho/rho_0)^a where the
// matrix is incompressible; elsewhere (below p_e, and unloading)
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
// state below the curve unloads elastically from its own alpha), for p' >
// p_e; below p_e the elastic step alone, so that virgin matter in tension
// opens its pores elastically, alpha > alpha_0, with h held at h(alpha_0).
// (Capped at alpha_0, as miluphcuda's alpha that never grows, the matter in
// tension would be its matrix's over alpha: sound speed c_0, not h c_0, 41
// times the elastic one for the paper's P-alpha ice; the step's Courant
// condition, from h c_0, fails there and the state diverges.)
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
  double a = 0.0;    // the power-law crush curve's exponent (0: the quadratic)
};

// the crush curve alpha_c(p)
inline double palpha_crush(const PAlphaParams &q, double p)
{
  if (p <= q.p_e) return q.alpha0;
  if (p >= q.p_s) return 1.0;
  if (q.a > 0.0) return std::max(1.0, q.alpha0 * std::pow(q.p_e / p, 1.0 / q.a));
  const double x = (q.p_s - p) / (q.p_s - q.p_e);
  return 1.0 + (q.alpha0 - 1.0) * x * x;
}

// h(alpha) of the elastic regime: the porous matter's sound speed over the matrix's
inline double palpha_h(const PAlphaParams &q, double alpha)
{
  alpha = std::min(alpha, q.alpha0);    // (beyond alpha_0 only in tension: h(alpha_0))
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

// alpha after a step from (alpha, p) to p', with the elastic slope at alpha
inline double palpha_step(const PAlphaParams &q, double alpha, double p, double p_new, double slope)
{
  const double elastic = alpha + slope * (p_new - p);
  return std::max(1.0, p_new > q.p_e ? std::min(elastic, palpha_crush(q, p_new)) : elastic);
}
inline double palpha_step(const PAlphaParams &q, double alpha, double p, double p_new)
{
  return palpha_step(q, alpha, p, p_new, palpha_elastic_slope(q, alpha));
}

// d alpha_c/dp on the crush curve (p_e < p < p_s)
inline double palpha_crush_slope(const PAlphaParams &q, double p)
{
  if (q.a > 0.0) return -palpha_crush(q, p) / (q.a * p);
  return -2.0 * (q.alpha0 - 1.0) * (q.p_s - p) / ((q.p_s - q.p_e) * (q.p_s - q.p_e));
}

// The distension and pressure of a step at bulk density rho: alpha' =
// palpha_step(alpha, p, p') with p' = P(alpha'), P(a) = p_s(a rho, e)/a the
// pressure at distension a (matrix(rho_s) gives p_s and dp_s/drho_s as .p
// and .dp_drho).  Solved in p': the step's alpha(p') falls with p' and P
// rises with a, so F(p') = P(alpha(p')) - p' falls, with F' = P'(a)
// alpha'(p') - 1 <= -1: one root, found by Newton's method from the step's
// pressure p (the steep crush curve, d alpha/dp times dP/d alpha ~ 1e4, makes
// a solve in alpha crawl), kept in the bracket F's signs give (bisection
// where a step leaves it or |F| has not halved), to round-off in p'.  Returns
// alpha' = alpha(p'); p_new = P(alpha'), its own pressure; at the matrix's
// state there (NaN and the state's alpha where it does not converge).
template <class Matrix, class State>
double palpha_solve(const PAlphaParams &q, double alpha, double p, double rho, const Matrix &matrix, double &p_new,
                    State &at)
{
  auto P = [&](double a, double &dP_da) {
    at = matrix(a * rho);
    dP_da = (rho * at.dp_drho - at.p / a) / a;
    return at.p / a;
  };
  const double slope = palpha_elastic_slope(q, alpha);
  auto alpha_of = [&](double pp, double &da_dp) {    // (palpha_step, with its slope in p')
    const double a = palpha_step(q, alpha, p, pp, slope);
    da_dp = a == 1.0 ? 0.0 : a == alpha + slope * (pp - p) ? slope : palpha_crush_slope(q, pp);
    return a;
  };
  double dP, da;
  p_new = P(alpha, dP);
  if (alpha_of(p_new, da) == alpha) return alpha;    // (nothing moved it: a set-up's evaluation keeps alpha bit for bit)
  double lo = -HUGE_VAL, hi = HUGE_VAL, F_last = HUGE_VAL;
  double pp = p;
  for (int it = 0; it < 100; it++) {
    const double a = alpha_of(pp, da);
    p_new = P(a, dP);
    const double F = p_new - pp;
    // (done at P's round-off: its matrix pressure K_0 mu rounds mu to 1e-16)
    if (std::fabs(F) <= 1e-15 * (std::fabs(pp) + q.K0 / a)) return a;
    (F > 0.0 ? lo : hi) = pp;
    // (where the matrix's P(a) does not rise, as in a shock EOS's expanded hot
    // matter, the fixed point's step p' -> P(alpha(p')), F' = -1)
    const double dF = dP * da - 1.0;
    double next = pp - F / (dF < -1.0 ? dF : -1.0);
    // (a Newton step leaves the bracket only towards its other, then finite,
    // end; on F's kinks, elastic to crush and the clamp at 1, it may cycle:
    // bisection where |F| has not halved)
    const bool bracketed = lo > -HUGE_VAL && hi < HUGE_VAL;
    if (!(next > lo && next < hi) || (bracketed && std::fabs(F) > 0.5 * F_last)) next = 0.5 * (lo + hi);
    F_last = std::fabs(F);
    if (std::fabs(next - pp) <= 4e-16 * std::fabs(pp)) {    // (p' itself at round-off)
      const double a_next = alpha_of(next, da);
      p_new = P(a_next, dP);
      return a_next;
    }
    pp = next;
  }
  p_new = std::nan("");    // (the state update flags it)
  return alpha;
}

}    // namespace ssph
