// SPDX-License-Identifier: GPL-2.0-only
// Tillotson's equation of state p(rho, e) (Tillotson 1962, General Atomic
// report GA-3216; in the form of Melosh 1989, Impact Cratering, and Benz &
// Asphaug 1999, Icarus 142, 5), with eta = rho/rho0, mu = eta - 1 and the
// specific internal energy e:
//   compressed (eta >= 1, or e <= E_iv):
//     p_c = [a + b/(e/(E0 eta^2) + 1)] rho e + A mu + B mu^2,
//   expanded (eta < 1 and e >= E_cv):
//     p_e = a rho e + [b rho e/(e/(E0 eta^2) + 1) + A mu exp(-beta (1/eta - 1))]
//           exp(-alpha (1/eta - 1)^2),
//   intermediate (eta < 1, E_iv < e < E_cv): linear in e between them,
//     p = [(e - E_iv) p_e + (E_cv - e) p_c]/(E_cv - E_iv),
// and the squared sound speed c^2 = dp/drho|_e + (p/rho^2) dp/de|_rho, the
// derivatives taken analytically in each regime.  The principal Hugoniot of
// matter at rest at (rho0, e = 0, p = 0) follows from the EOS itself with the
// Rankine-Hugoniot energy jump e = p (1/rho0 - 1/rho)/2 (tillotson_hugoniot).
// The law's mathematics; physics/laws/tillotson.h makes it a material's EOS.
#pragma once

#include <cmath>

namespace ssph {

struct TillotsonParams {
  double rho0, A, B, E0, E_iv, E_cv, a, b, alpha, beta;
};

// the pressure and its partial derivatives dp/drho at fixed e and dp/de at fixed rho
struct TillotsonState {
  double p, dp_drho, dp_de;
  double sound_speed_squared(double rho) const { return dp_drho + p / (rho * rho) * dp_de; }
};

namespace tillotson_detail {

  // the compressed form and its derivatives
  inline TillotsonState compressed(const TillotsonParams &q, double rho, double e)
  {
    const double eta = rho / q.rho0, mu = eta - 1.0;
    const double w = e / (q.E0 * eta * eta) + 1.0;    // d w/drho = -2 (w - 1)/rho, dw/de = 1/(E0 eta^2)
    const double g = q.a + q.b / w;
    TillotsonState s;
    s.p = g * rho * e + q.A * mu + q.B * mu * mu;
    s.dp_de = g * rho - q.b / (w * w) * rho * e / (q.E0 * eta * eta);
    s.dp_drho = g * e + q.b / (w * w) * 2.0 * (w - 1.0) * e + (q.A + 2.0 * q.B * mu) / q.rho0;
    return s;
  }

  // the expanded form and its derivatives (z = 1/eta - 1, dz/drho = -1/(eta rho))
  inline TillotsonState expanded(const TillotsonParams &q, double rho, double e)
  {
    const double eta = rho / q.rho0, mu = eta - 1.0, z = 1.0 / eta - 1.0, dz = -1.0 / (eta * rho);
    const double w = e / (q.E0 * eta * eta) + 1.0;
    const double Ea = std::exp(-q.alpha * z * z), Eb = std::exp(-q.beta * z);
    const double inner = q.b * rho * e / w + q.A * mu * Eb;
    TillotsonState s;
    s.p = q.a * rho * e + inner * Ea;
    const double dinner_de = q.b * rho / w - q.b * rho * e / (w * w) / (q.E0 * eta * eta);
    const double dinner_drho = q.b * e / w + q.b * rho * e / (w * w) * 2.0 * (w - 1.0) / rho +
        q.A / q.rho0 * Eb + q.A * mu * Eb * (-q.beta * dz);
    s.dp_de = q.a * rho + dinner_de * Ea;
    s.dp_drho = q.a * e + dinner_drho * Ea + inner * Ea * (-2.0 * q.alpha * z * dz);
    return s;
  }

}    // namespace tillotson_detail

inline TillotsonState tillotson(const TillotsonParams &q, double rho, double e)
{
  using namespace tillotson_detail;
  if (rho >= q.rho0 || e <= q.E_iv) return compressed(q, rho, e);
  if (e >= q.E_cv) return expanded(q, rho, e);
  const TillotsonState c = compressed(q, rho, e), x = expanded(q, rho, e);
  const double span = q.E_cv - q.E_iv, f = (e - q.E_iv) / span;
  TillotsonState s;
  s.p = f * x.p + (1.0 - f) * c.p;
  s.dp_drho = f * x.dp_drho + (1.0 - f) * c.dp_drho;
  s.dp_de = f * x.dp_de + (1.0 - f) * c.dp_de + (x.p - c.p) / span;
  return s;
}

// A point of the principal Hugoniot (from rest at rho0, e = 0, p = 0)
struct HugoniotPoint {
  double rho, p, e, shock_speed, particle_speed;
};

// The principal Hugoniot at the density rho > rho0: the pressure p with
// p = p_EOS(rho, e(p)), e(p) = p (1/rho0 - 1/rho)/2, by Newton's method on
// p (the EOS rises with e: one root), and the shock and particle speeds of
// mass and momentum, U_s = sqrt(p rho/(rho0 (rho - rho0))),
// u_p = sqrt(p (1/rho0 - 1/rho)).  Started on the cold curve; where Newton's
// method leaves p > 0 (near the limiting compression of the low-energy
// Grueneisen parameter, 1 + 2/(a + b): 2 for basalt) the point is NaN.
inline HugoniotPoint tillotson_hugoniot(const TillotsonParams &q, double rho)
{
  const double dv = 1.0 / q.rho0 - 1.0 / rho;
  double p = tillotson(q, rho, 0.0).p;    // the cold curve: a start below the root
  for (int k = 0; k < 100; k++) {
    const TillotsonState s = tillotson(q, rho, 0.5 * p * dv);
    const double f = s.p - p, df = 0.5 * dv * s.dp_de - 1.0;
    const double step = f / df;
    p -= step;
    if (std::fabs(step) <= 1e-15 * std::fabs(p)) break;
  }
  if (!(p > 0.0)) p = std::nan("");
  HugoniotPoint h;
  h.rho = rho;
  h.p = p;
  h.e = 0.5 * p * dv;
  h.shock_speed = std::sqrt(p * rho / (q.rho0 * (rho - q.rho0)));
  h.particle_speed = std::sqrt(p * dv);
  return h;
}

}    // namespace ssph
