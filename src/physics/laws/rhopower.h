// SPDX-License-Identifier: GPL-2.0-only
// A von Mises yield stress that is a power of the density, Y = Y_0
// (rho/rho_0)^n: a porous grain agglomerate's, whose Y = sqrt(2 T Sigma/3)
// with T = T_0 phi^b and Sigma = Sigma_0 phi^a is Y_0 phi^((a + b)/2)
// (Schaefer, Speith & Kley 2007, A&A 470, 733), for an EOS that does not
// imply it (the paper's ice on P-alpha: Y_0 = 1549.2 Pa, n = 5.5).
#pragma once

#include "../eos.h"
#include "../law.h"

#include <cmath>

namespace ssph {

class RhoPowerYield final : public Strength {
 public:
  RhoPowerYield(double Y0, double n, double rho0) : Y0_(Y0), n_(n), rho0_(rho0) {}
  double yield_stress(double rho, double, double) const override { return Y0_ * std::pow(rho / rho0_, n_); }

 private:
  double Y0_, n_, rho0_;
};

inline LawEntry rhopower_law()
{
  LawEntry e;
  e.kind = LawKind::STRENGTH;
  e.name = "rhopower";
  e.summary = "a von Mises yield stress Y_0 (rho/rho_0)^n, a grain agglomerate's";
  e.reference =
      "@Article{Schaefer2007,\n author = {C. Sch\\\"afer and R. Speith and W. Kley},\n title = {Collisions between "
      "equal sized ice grain agglomerates},\n journal = {Astronomy and Astrophysics},\n year = 2007,\n volume = 470,\n"
      " pages = {733--739}\n}\n\n";
  e.keys = {{"rhopower_yield", "Pa", LawKey::POSITIVE, required_key,
             "von Mises yield stress :math:`Y_0` at ``density`` :math:`\\rho_0`"},
            {"rhopower_exponent", "", LawKey::NON_NEGATIVE, required_key,
             "exponent :math:`n` of :math:`Y = Y_0(\\rho/\\rho_0)^n`"}};
  e.make_strength = [](const LawParams &q, const Eos &eos) {
    return std::make_shared<RhoPowerYield>(q("rhopower_yield"), q("rhopower_exponent"), eos.rho0());
  };
  return e;
}

}    // namespace ssph
