// SPDX-License-Identifier: GPL-2.0-only
// Tillotson's equation of state as a material's EOS (eos tillotson): p(rho, e)
// of physics/tillotson.h (Tillotson 1962, General Atomic report GA-3216;
// Melosh 1989, Impact Cratering; Benz & Asphaug 1999, Icarus 142, 5), its
// atoms carrying the specific internal energy e.  The sound speed is kept
// at or above sqrt(A/rho0), the bulk speed of the reference state, where the
// expanded or intermediate regimes give a smaller or an imaginary one (the
// wave speed Benz & Asphaug 1999 take for the time step).  K(rho), for a
// shear_ratio and the cold energy, is that of the cold matter (e = 0):
// p = A mu + B mu^2.  No history.
#pragma once

#include "../eos.h"
#include "../law.h"
#include "../tillotson.h"

#include <algorithm>
#include <cmath>

namespace ssph {

class TillotsonEos final : public Eos {
 public:
  explicit TillotsonEos(const TillotsonParams &q) : q_(q), c0_squared_(q.A / q.rho0) {}
  bool internal_energy() const override { return true; }
  void evaluate_energy(double rho, double e, double *, double &p, double &c, double &dp_de) const override
  {
    const TillotsonState s = tillotson(q_, rho, e);
    p = s.p;
    dp_de = s.dp_de;
    c = sound_speed(s, rho);
  }
  // the sound speed of state s at rho, floored at Benz & Asphaug's sqrt(A/rho0)
  double sound_speed(const TillotsonState &s, double rho) const
  {
    return std::sqrt(std::max(s.sound_speed_squared(rho), c0_squared_));
  }
  void evaluate(double rho, double *state, double &p, double &c) const override
  {
    double dp_de;
    evaluate_energy(rho, 0.0, state, p, c, dp_de);
  }
  // rho dp/drho of the cold matter: eta (A + 2 B mu)
  double bulk_modulus(double rho) const override
  {
    const double eta = rho / q_.rho0;
    return eta * (q_.A + 2.0 * q_.B * (eta - 1.0));
  }
  // int_{rho0}^{rho} (A mu + B mu^2)/rho'^2 drho'
  double specific_energy(double rho, const double *) const override
  {
    const double eta = rho / q_.rho0, l = std::log(eta);
    return (q_.A * (l + 1.0 / eta - 1.0) + q_.B * (eta - 2.0 * l - 1.0 / eta)) / q_.rho0;
  }
  double rho0() const override { return q_.rho0; }
  const TillotsonParams &params() const { return q_; }

 private:
  TillotsonParams q_;
  double c0_squared_;
};

// Tillotson's parameters from a material block's keys, at the reference
// density rho0, the moduli A and B scaled by the stiffness (also a porosity
// model's matrix's)
inline TillotsonParams tillotson_params(const LawParams &q, double rho0, double stiffness)
{
  if (!(q("tillotson_Ecv") > q("tillotson_Eiv"))) q.fail("tillotson_Ecv", "must exceed tillotson_Eiv");
  return {rho0,
          stiffness * q("tillotson_A"),
          stiffness * q("tillotson_B"),
          q("tillotson_E0"),
          q("tillotson_Eiv"),
          q("tillotson_Ecv"),
          q("tillotson_a"),
          q("tillotson_b"),
          q("tillotson_alpha"),
          q("tillotson_beta")};
}

inline LawEntry tillotson_law()
{
  LawEntry e;
  e.kind = LawKind::EOS;
  e.name = "tillotson";
  e.summary = "Tillotson's p(rho, e), compressed, expanded and intermediate (Tillotson 1962; Benz & Asphaug 1999)";
  e.reference =
      "@Article{Benz1999,\n author = {W. Benz and E. Asphaug},\n title = {Catastrophic disruptions revisited},\n"
      " journal = {Icarus},\n year = 1999,\n volume = 142,\n pages = {5--20}\n}\n\n";
  e.keys = {{"tillotson_A", "Pa", LawKey::POSITIVE, required_key, "bulk modulus :math:`A`"},
            {"tillotson_B", "Pa", LawKey::NON_NEGATIVE, required_key, "non-linear compression modulus :math:`B`"},
            {"tillotson_E0", "J/kg", LawKey::POSITIVE, required_key, "specific energy :math:`E_0`"},
            {"tillotson_Eiv", "J/kg", LawKey::POSITIVE, required_key,
             "specific energy of incipient vaporisation :math:`E_{iv}`"},
            {"tillotson_Ecv", "J/kg", LawKey::POSITIVE, required_key,
             "specific energy of complete vaporisation :math:`E_{cv} > E_{iv}`"},
            {"tillotson_a", "", LawKey::NON_NEGATIVE, required_key, "Tillotson's :math:`a`"},
            {"tillotson_b", "", LawKey::NON_NEGATIVE, required_key, "Tillotson's :math:`b`"},
            {"tillotson_alpha", "", LawKey::NON_NEGATIVE, required_key, "Tillotson's :math:`\\alpha`"},
            {"tillotson_beta", "", LawKey::NON_NEGATIVE, required_key, "Tillotson's :math:`\\beta`"}};
  e.outputs = {{"rho0p", "kg/m^3", "reference density (rho0)"}};
  e.make_eos = [](const LawParams &q, double rho0, double stiffness) {
    return std::make_shared<TillotsonEos>(tillotson_params(q, rho0, stiffness));
  };
  return e;
}

}    // namespace ssph
