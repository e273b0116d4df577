// SPDX-License-Identifier: GPL-2.0-only
// The P-alpha model of porous matter (physics/palpha.h: Herrmann 1969;
// Carroll & Holt 1972; Jutzi, Benz & Michel 2008) on Tillotson's EOS of the
// matrix (physics/tillotson.h), as a material's EOS (eos palpha): the
// material's density is the porous matter's, rho0 = rho_s0/alpha_0, and the
// matrix's reference density rho_s0 = alpha_0 rho0; the atoms carry the
// specific internal energy e (the compaction's work is in it) and, as
// history, the distension alpha and the pressure of its last step.  The sound
// speed: h(alpha) times the matrix's at (alpha rho, e) (Jutzi et al.'s linear
// c(alpha) between c_e and c_0, which the matrix's rises from where it is
// compressed).  K(rho), for a shear_ratio, is rho (h c_0)^2 at alpha =
// rho_s0/rho (the elastic modulus of matter compacted from virgin along an
// incompressible matrix: rho0 c_e^2 at rho0); the cold energy the matrix's at
// alpha rho per unit mass.
#pragma once

#include "../eos.h"
#include "../law.h"
#include "../palpha.h"
#include "tillotson.h"

#include <algorithm>
#include <cmath>

namespace ssph {

class PAlphaEos final : public Eos {
 public:
  enum { ALPHA, PALPHA };
  PAlphaEos(const TillotsonParams &matrix, const PAlphaParams &q, double rho0)
      : matrix_(matrix), q_(q), rho0_(rho0)
  {
  }
  bool internal_energy() const override { return true; }
  void init_state(double *state) const override
  {
    state[ALPHA] = q_.alpha0;
    state[PALPHA] = 0.0;
  }
  void evaluate_energy(double rho, double e, double *state, double &p, double &c, double &dp_de) const override
  {
    const TillotsonParams &m = matrix_.params();
    TillotsonState s;    // (the matrix at the solution)
    const double alpha = palpha_solve(q_, state[ALPHA], state[PALPHA], rho,
                                      [&](double rho_s) { return tillotson(m, rho_s, e); }, p, s);
    state[ALPHA] = alpha;
    state[PALPHA] = p;
    dp_de = s.dp_de / alpha;
    c = palpha_h(q_, alpha) * matrix_.sound_speed(s, alpha * rho);
  }
  void evaluate(double rho, double *state, double &p, double &c) const override
  {
    double dp_de;
    evaluate_energy(rho, 0.0, state, p, c, dp_de);
  }
  // (alpha, solved to 1e-14, moves p by the matrix's modulus over alpha, rho c_s^2, not the porous rho c^2)
  double precision_modulus(double rho, const double *state, double c) const override
  {
    const double cs = c / palpha_h(q_, state[ALPHA]);
    return rho * cs * cs;
  }
  // K(rho) along the compaction of an incompressible matrix, alpha = rho_s0/rho: rho (h c_0)^2
  double bulk_modulus(double rho) const override
  {
    const double c = palpha_sound_speed(q_, std::max(1.0, matrix_.rho0() / rho));
    return rho * c * c;
  }
  double specific_energy(double rho, const double *state) const override
  {
    return matrix_.specific_energy((state ? state[ALPHA] : q_.alpha0) * rho, nullptr);
  }
  double output(int k, double /*rho*/, const double *state) const override
  {
    if (k == ALPHA || k == PALPHA) return state ? state[k] : (k == ALPHA ? q_.alpha0 : 0.0);
    return matrix_.rho0() / (state ? state[ALPHA] : q_.alpha0);    // rho0p
  }
  double rho0() const override { return rho0_; }
  const PAlphaParams &params() const { return q_; }
  const TillotsonParams &matrix() const { return matrix_.params(); }

 private:
  TillotsonEos matrix_;
  PAlphaParams q_;
  double rho0_;
};

inline LawEntry palpha_law()
{
  LawEntry e;
  e.kind = LawKind::EOS;
  e.name = "palpha";
  e.summary = "P-alpha porosity (Herrmann 1969; Jutzi et al. 2008) on Tillotson's matrix";
  e.reference =
      "@Article{Jutzi2008,\n author = {M. Jutzi and W. Benz and P. Michel},\n title = {Numerical simulations of "
      "impacts involving porous bodies {I}. Implementing sub-resolution porosity in a {3D} {SPH} hydrocode},\n"
      " journal = {Icarus},\n year = 2008,\n volume = 198,\n pages = {242--255}\n}\n\n";
  e.keys = tillotson_law().keys;    // the matrix's (tillotson_A is its bulk modulus at rho_s0)
  e.keys.push_back({"palpha_alpha0", "", LawKey::AT_LEAST_ONE, required_key,
                    "distension :math:`\\alpha_0 = \\rho_{s0}/\\rho_0` of the virgin matter (``density`` is "
                    ":math:`\\rho_0`)"});
  e.keys.push_back({"palpha_alphae", "", LawKey::NON_NEGATIVE, 0.0,
                    "distension :math:`\\alpha_e` of the elastic sound speed; 0: :math:`\\alpha_0`"});
  e.keys.push_back({"palpha_pe", "Pa", LawKey::POSITIVE, required_key, "elastic limit :math:`p_e`"});
  e.keys.push_back({"palpha_ps", "Pa", LawKey::NON_NEGATIVE, 0.0,
                    "full-compaction pressure :math:`p_s > p_e` of the quadratic crush curve (required for it); "
                    "0 with ``palpha_exponent``: :math:`p_e\\alpha_0^a`"});
  e.keys.push_back({"palpha_exponent", "", LawKey::NON_NEGATIVE, 0.0,
                    "exponent :math:`a` of the power-law crush curve :math:`\\alpha_c = \\alpha_0 (p_e/p)^{1/a}` "
                    "(the power-law strength :math:`\\Sigma_0\\varphi^a` of an agglomerate); 0: Jutzi et al.'s quadratic"});
  e.keys.push_back({"palpha_ce", "m/s", LawKey::POSITIVE, required_key,
                    "elastic sound speed :math:`c_e` of the porous matter at :math:`\\alpha_e`"});
  e.history = {{"alpha", "", "distension alpha = rho_s/rho", 0.0},
               {"palpha", "Pa", "pressure of the distension's last step", 0.0}};
  e.outputs = {{"rho0p", "kg/m^3", "reference density rho_s0/alpha"}};
  e.make_eos = [](const LawParams &q, double rho0, double stiffness) {
    const double alpha0 = q("palpha_alpha0"), a = q("palpha_exponent");
    const double ps = a > 0.0 ? q("palpha_pe") * std::pow(alpha0, a) : q("palpha_ps");
    if (a > 0.0 && q("palpha_ps") != 0.0) q.fail("palpha_ps", "is p_e alpha_0^a with palpha_exponent (give 0 or leave it out)");
    if (a == 0.0 && ps == 0.0) q.fail("palpha_ps", "is required for the quadratic crush curve (or give palpha_exponent)");
    if (!(ps > q("palpha_pe")))
      q.fail(a > 0.0 ? "palpha_alpha0" : "palpha_ps", a > 0.0 ? "must exceed 1 for a power-law crush curve" : "must exceed palpha_pe");
    const double rho_s0 = alpha0 * rho0;
    const TillotsonParams m = tillotson_params(q, rho_s0, stiffness);
    PAlphaParams p;
    p.alpha0 = alpha0;
    p.alpha_e = q("palpha_alphae") > 0.0 ? q("palpha_alphae") : alpha0;
    if (p.alpha_e > alpha0 || p.alpha_e < 1.0) q.fail("palpha_alphae", "must lie between 1 and palpha_alpha0 (or be 0)");
    p.p_e = q("palpha_pe");
    p.p_s = ps;
    p.a = a;
    p.c0 = std::sqrt(m.A / rho_s0);
    p.ce = std::sqrt(stiffness) * q("palpha_ce");
    if (!(p.ce <= p.c0)) q.fail("palpha_ce", "must not exceed the matrix's sound speed sqrt(tillotson_A/(alpha0 rho0))");
    p.K0 = m.A;
    // (h falls linearly in alpha from 1: positive up to alpha_0, or the elastic regime would grow alpha under pressure)
    if (alpha0 > 1.0 && p.alpha_e == 1.0 && p.ce != p.c0)
      q.fail("palpha_alphae", "must exceed 1 where palpha_ce differs from the matrix's sound speed");
    if (!(palpha_h(p, alpha0) > 0.0))
      q.fail("palpha_ce", "gives h(alpha_0) = 1 + (alpha_0 - 1)(c_e - c_0)/(c_0 (alpha_e - 1)) <= 0");
    return std::make_shared<PAlphaEos>(m, p, rho0);
  };
  return e;
}

}    // namespace ssph
