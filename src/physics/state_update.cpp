// SPDX-License-Identifier: GPL-2.0-only
#include "state_update.h"

#include "artificial_stress.h"
#include "correction.h"
#include "hooke.h"
#include "voigt.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ssph {

namespace {

  // the factor 1 + x of a density step: exact in compression (x >= 0); in
  // expansion 1/(1 - x + x^2 - x^3) = 1 + x + O(x^4), which stays positive
  // however large the step (and joins 1 + x at 0 with three derivatives)
  inline double density_factor(double x)
  {
    return x >= 0.0 ? 1.0 + x : 1.0 / (1.0 + (-x) * (1.0 + (-x) * (1.0 + (-x))));
  }

  using RowMajor3 = Eigen::Matrix<double, 3, 3, Eigen::RowMajor>;

  void invalidate(AtomUpdate &out, const char *what, double value)
  {
    if (out.invalid) return;
    out.invalid = what;
    out.invalid_value = value;
  }

  // the artificial stress of sigma and its force form: R itself, or P R P K of
  // the artificial forces' own moment matrix Ma (angular), scaled to a mean
  // eigenvalue of one, which makes those forces torque-free as well
  void artificial(const Scheme &scheme, const Plan &plan, int dim, const Eigen::Matrix3d &sigma,
                  double rho, const double *moments, AtomUpdate &out)
  {
    const Eigen::Matrix3d Ri = artificial_stress(sigma, rho, scheme.as_eps, dim);
    sym_to6(Ri, out.R);
    Eigen::Map<RowMajor3> Rf(out.Rf);
    if (!plan.art_moments) {    // (in a fluid scene R is isotropic: central forces, no torque)
      Rf = Ri;
      return;
    }
    const Eigen::Matrix3d Ma = sym_from6(moments + Plan::BA);
    const double mean = Ma.trace() / dim;
    if (mean > 0.0) {
      const auto t = torque_free_correction(Ma / mean, dim, scheme.correction_limit);
      Rf = t.Q * Ri * t.R;
    } else {
      Rf.setZero();    // no neighbour within reach of the artificial forces
    }
  }

}    // namespace

namespace {

  // continuity (but for whole) with the uncorrected divergence (the paper
  // corrects only the strain and rotation rates): d rho_i/dt = -sum_j m_j (w_j - w_i).grad_i W_ij
  // does not depend on rho_i, so the midpoint sums give its step exactly,
  // rho' = rho + d (the increment of the summation density to third order;
  // in expansion a positive form equal to it to fourth order: density_factor).
  // (rho exp(d/rho), the step of d ln rho/dt = -tr G/rho, is off by d^2/(2 rho)
  // each step, of one sign: a first-order energy error.)  Returns rho'.
  template <Correction C>
  double continuity_step(const Scheme &scheme, int dim, double dt, const AtomStep &in, AtomUpdate &out)
  {
    const double r_old = in.rho;
    const Eigen::Map<const RowMajor3> Gs(in.sums + Plan::G);
    double r = r_old;
    if (C == Correction::WHOLE) {
      // whole: the corrected divergence tr(Q G R) in the continuity equation,
      // d ln rho/dt = -tr(Q G R), whose right-hand side does not depend on rho
      // where the correction acts fully (the weight cancels): the midpoint rule
      // of ln rho is its step.  In the taper band the operator depends on the
      // density: a second pass takes it at the midpoint of the first (the rates
      // take that of the step's midpoint, the same to second order)
      double rm = r_old;
      for (int pass = 0; pass < 2; pass++) {
        const auto t = torque_free_correction(sym_from6(in.sums + Plan::B) / rm, dim, scheme.correction_limit);
        const double tr = (t.Q * (Gs / rm) * t.R).trace();
        r = dt > 0.0 ? r_old * std::exp(-dt * tr) : r_old;
        out.drho = dt > 0.0 ? (r - r_old) / dt : -r_old * tr;
        if (t.rank == dim) break;    // (fully corrected: the density cancels)
        rm = 0.5 * (r_old + r);
      }
    } else if (dt > 0.0) {
      r = r_old * density_factor(-dt * Gs.trace() / r_old);
      out.drho = (r - r_old) / dt;
    } else {
      out.drho = -Gs.trace();
    }
    return r;
  }

  // the equation of state at rho' = r (it may move the history, e.g. rho0' of a
  // porous law) and the irreversible work of the step, of the process it went through
  // (u_old and u_new: the specific energies of the step's ends, where it dissipates)
  void eos_step(const Material &mat, double dt, const AtomStep &in, double r, AtomUpdate &out, double &p,
                double &c, double &u_old, double &u_new)
  {
    const Eos &eos = *mat.eos;
    const bool dissipates = dt > 0.0 && eos.dissipative();
    u_old = dissipates ? eos.specific_energy(in.rho, in.eos) : 0.0;
    eos.evaluate(r, in.eos, p, c);
    if (dissipates) {
      out.eos_process = eos.process(in.eos);
      if (out.eos_process != Eos::NONE) {
        u_new = eos.specific_energy(r, in.eos);
        out.work_eos = in.mass * irreversible_work(in.rho, in.pressure, u_old, r, p, u_new);
      }
    }
  }

  // The step of the specific internal energy of an EOS of e: e' = base +
  // (p_F/rho'^2) drho/2, base holding e, the heat, the stress work and the
  // trapezoid's old end, p_F = tension_share(p, D) p(rho', e') (what the
  // forces feel); Newton's method on e' (its derivative 1 - (drho/2) dp/de/rho'^2
  // is near 1 for a step that resolves the sound: a few iterations).  The
  // EOS's history moves once, at the solution.  Returns e', with p and c there.
  // (NaN where the iterations do not converge: the update names it invalid)
  double energy_solve(const Eos &eos, int width, double r, double base, double half_dr, double damage,
                      double *state, double &p, double &c)
  {
    const double k = half_dr / (r * r);
    double e = base, dp_de = 0.0, scratch[Eos::max_energy_history];
    bool converged = false;
    double last = std::numeric_limits<double>::infinity();
    for (int it = 0; it < 40 && !converged; it++) {
      std::copy(state, state + width, scratch);
      eos.evaluate_energy(r, e, scratch, p, c, dp_de);
      const double share = tension_share(p, damage);
      const double step = (e - base - k * share * p) / (1.0 - k * share * dp_de);
      e -= step;
      // (done at round-off, or where the steps stop falling at the EOS's own
      // precision: an EOS that solves for its history, P-alpha's distension,
      // gives p to a few 1e-14 of its precision modulus, e to k times that)
      const double scale = std::fabs(e) + std::fabs(base) + std::fabs(k * share * p);
      const double floor = 1e-10 * scale + 1e-12 * std::fabs(k) * eos.precision_modulus(r, scratch, c);
      converged = std::fabs(step) <= 1e-15 * scale || (std::fabs(step) >= 0.5 * last && std::fabs(step) <= floor);
      last = std::fabs(step);
    }
    if (!converged) return std::nan("");
    eos.evaluate_energy(r, e, state, p, c, dp_de);
    return e;
  }

  // the velocity gradient L of the deviatoric rates from the midpoint's G:
  // rates corrects it all or nothing (the paper), consistent and angular (and
  // whole) with their operator (Q, R) of the midpoint configuration
  template <Correction C>
  Eigen::Matrix3d deviatoric_rates(const Scheme &scheme, int dim, const AtomStep &in, const Eigen::Matrix3d &Gm,
                                   double r_mid, bool strength, bool consistent_force, AtomUpdate &out)
  {
    out.correction_rank = 0.0;
    Eigen::Matrix3d L = Gm;
    if (strength && C == Correction::RATES) {
      const auto res = correction_tensor(sym_from6(in.sums + Plan::B) / r_mid, dim, scheme.correction_limit);
      if (res.corrected) {
        L = Gm * res.C;
        out.correction_rank = dim;
      }
    } else if (consistent_force) {
      const auto op = torque_free_correction(sym_from6(in.sums + Plan::B) / r_mid, dim, scheme.correction_limit,
                                             C != Correction::CONSISTENT);
      L = op.Q * Gm * op.R;
      out.correction_rank = op.rank;
    }
    return L;
  }

  // The Hooke/Jaumann step of S with the rates L and the stress chain (the
  // plastic return, which may change p), into out.S and out.dS; the
  // stress-rate work of the step: the change of the stored shear energy and
  // the chain's work, less the stress power of the trapezoid stress
  // (fix_ssph.h).  Returns the new S (at dt = 0 the state's, with its rate).
  // With damage (D_old at the step's start, out.damage at its end) the stored
  // shear energy is (1 - D) e_s, the stress power that of (1 - D) S, and the
  // chain's work less what damage released from the tension energy (which the
  // pressure forces' work balances, not the stress-rate law).
  template <bool DMG>
  Eigen::Matrix3d stress_step(const Material &mat, int dim, double dt, const AtomStep &in, const Eigen::Matrix3d &L,
                              const Eigen::Matrix3d &D, double r, double r_mid, double mu, double D_old,
                              double &p, double &released_bulk, AtomUpdate &out)
  {
    const Eigen::Matrix3d Sold = sym_from6(in.S);
    Eigen::Matrix3d Snew, dS;
    if (dt > 0.0) {
      sym_to6(jaumann_stress_update(L, Sold, mu, dt), out.S);
      double work_chain = 0.0;
      if (in.chain_length > 0) {
        StressPoint at{r, p, mu, in.mass, out.S, in.S, &mat, in.rho, in.pressure, in.eos, dt, in.id, dim,
                       in.population, in.material_volume, D_old, 0.0};
        for (int k = 0; k < in.chain_length; k++) {
          out.work_stage[k] = in.chain[k].model->apply(at, in.chain[k].state);
          work_chain += out.work_stage[k];
        }
        p = at.p;
        if (DMG) {
          out.damage = at.damage;
          released_bulk = at.released_bulk;
        }
      }
      Snew = sym_from6(out.S);
      // (without damage the factors are the constant 1: the same bits as the intact formula)
      const double a = DMG ? 1.0 - D_old : 1.0, b = DMG ? 1.0 - out.damage : 1.0;
      const double power = 0.5 * (a * Sold + b * Snew).cwiseProduct(D).sum() / r_mid;
      out.stress_work = power * dt;
      out.work_stress_rate = in.mass *
              (b * mat.specific_shear_energy(r, Snew.squaredNorm()) -
               a * mat.specific_shear_energy(in.rho, Sold.squaredNorm()) - power * dt) +
          (DMG ? work_chain - released_bulk : work_chain);
      dS = (Snew - Sold) / dt;
    } else {
      Snew = Sold;
      dS = jaumann_stress_rate(L, Sold, mu);
    }
    out.strain_rate = D.norm();
    sym_to6(Snew, out.S);
    sym_to6(dS, out.dS);
    return Snew;
  }

  // force stress F = (Q S R - p I)/rho^2 (Q = R = I: correction off or rates):
  // the momentum equation f_i = sum_j m_i m_j (F_i + F_j - Pi_ij I) grad_i W_ij
  // is the adjoint of the rates L = Q G R and of the continuity equation's tr G.
  // Over a step the pairing is that of the trapezoid: the force of x(n+1) takes
  // the state and the operator of x(n+1) (B of the force configuration and
  // rho(n+1)), the rates those of the midpoint, so that the force work and the
  // stress power of a step agree to third order in dt (the operator of the
  // midpoint in the force of x(n+1) would lag it by half a step: first order);
  // angular's operator is also torque-free
  // (Snew and pI: the stress the forces feel, damaged)
  template <Correction C>
  void force_stress(const Scheme &scheme, int dim, const AtomStep &in, const Eigen::Matrix3d &Snew,
                    const Eigen::Matrix3d &pI, double r, bool consistent_force, AtomUpdate &out)
  {
    Eigen::Map<RowMajor3> F(out.F);
    if (consistent_force) {
      const auto t = torque_free_correction(sym_from6(in.moments + Plan::BF) / r, dim, scheme.correction_limit,
                                            C != Correction::CONSISTENT);
      F = C == Correction::WHOLE ? Eigen::Matrix3d(t.Q * (Snew - pI) * t.R / (r * r))
                                 : Eigen::Matrix3d((t.Q * Snew * t.R - pI) / (r * r));
    } else {
      F = (Snew - pI) / (r * r);
    }
  }

}    // namespace

// the update compiled for the scheme's correction and artificial stress (update_for):
// continuity, equation of state, rates, stress step and chain, force stress
template <Correction C, bool ART, bool DMG>
void update_as(const Scheme &scheme, const Plan &plan, int dim, double dt, const AtomStep &in,
               AtomUpdate &out)
{
  const Material &mat = *in.mat;
  out.invalid = nullptr;
  out.work_eos = out.work_stress_rate = 0.0;
  out.eos_process = Eos::NONE;
  for (int k = 0; k < in.chain_length; k++) out.work_stage[k] = 0.0;
  out.strain_rate = 0.0;

  const double r = continuity_step<C>(scheme, dim, dt, in, out);
  out.rho = r;
  if (!(r > 0.0) || !std::isfinite(r)) {
    invalidate(out, "density", r);
    return;
  }
  // the rates take the density of the midpoint they are of, (rho + rho')/2
  const double r_mid = 0.5 * (in.rho + r);
  const Eigen::Matrix3d Gm = Eigen::Map<const RowMajor3>(in.sums + Plan::G) / r_mid;
  const double div = Gm.trace();

  // the damage of the step's start (of the chain's states; only a material's
  // fracture model damages)
  double D_old = 0.0;
  if (DMG && mat.fracture)
    for (int k = 0; k < in.chain_length; k++) D_old = std::max(D_old, in.chain[k].model->damage(in.chain[k].state));
  out.damage = D_old;
  double released_bulk = 0.0;
  const double mu = mat.shear_modulus(r);

  const bool strength = mat.has_strength();
  const bool consistent_force = C == Correction::WHOLE ||
      (strength && (C == Correction::CONSISTENT || C == Correction::ANGULAR));
  const Eigen::Matrix3d L = deviatoric_rates<C>(scheme, dim, in, Gm, r_mid, strength, consistent_force, out);
  const Eigen::Matrix3d D = 0.5 * (L + L.transpose());

  double p, c, u_old = 0.0, u_new = 0.0;
  const bool energetic = mat.eos->internal_energy();
  // an EOS of e: the heat, the trapezoid's old end and, for the chain's
  // pressure, the stress work of the trial stress (its difference to the
  // stress's the chain leaves is of the step's order squared)
  double e_base = 0.0, half_dr = 0.0, history[Eos::max_energy_history];
  const int width = energetic ? mat.history_width() : 0;
  if (energetic && dt > 0.0) {
    std::copy(in.eos, in.eos + width, history);
    const double p_old = tension_share(in.pressure, D_old) * in.pressure;
    half_dr = 0.5 * (r - in.rho);
    e_base = in.energy + in.heat / in.mass + half_dr * p_old / (in.rho * in.rho);
    double trial = 0.0;
    if (strength) {
      const Eigen::Matrix3d Sold = sym_from6(in.S);
      const Eigen::Matrix3d St = jaumann_stress_update(L, Sold, mu, dt);
      trial = 0.5 * (DMG ? 1.0 - D_old : 1.0) * (Sold + St).cwiseProduct(D).sum() / r_mid * dt;
    }
    out.energy = energy_solve(*mat.eos, width, r, e_base + trial, half_dr, D_old, in.eos, p, c);
  } else if (energetic) {
    double dp_de;
    mat.eos->evaluate_energy(r, in.energy, in.eos, p, c, dp_de);
    out.energy = in.energy;
  } else {
    eos_step(mat, dt, in, r, out, p, c, u_old, u_new);
    out.energy = 0.0;
  }
  const double p_eos = p;
  out.stress_work = 0.0;
  Eigen::Matrix3d Snew = Eigen::Matrix3d::Zero();
  if (strength) {
    Snew = stress_step<DMG>(mat, dim, dt, in, L, D, r, r_mid, mu, D_old, p, released_bulk, out);
  } else {
    sym_to6(Snew, out.S);
    sym_to6(Snew, out.dS);
  }
  if (energetic && dt > 0.0) {
    // e' with the stress work of the stress the chain left, and the damage after it;
    // the stress work and the heat are the state's own, not the stress-rate tally's
    // (p is the EOS's of (rho', e'): no model of the chain changes the pressure of such matter)
    std::copy(history, history + width, in.eos);    // (the history of the step's start moves once more)
    out.energy = energy_solve(*mat.eos, width, r, e_base + out.stress_work, half_dr, out.damage, in.eos, p, c);
    out.work_stress_rate = 0.0;
  }
  if (energetic && !std::isfinite(out.energy)) invalidate(out, "internal energy", out.energy);
  const double cdt = mat.eos->signal_speed(r, in.eos, c);

  if (!std::isfinite(p)) invalidate(out, "pressure", p);
  if (!std::isfinite(c)) invalidate(out, "sound speed", c);
  const double s_sum = out.S[0] + out.S[1] + out.S[2] + out.S[3] + out.S[4] + out.S[5];
  if (!std::isfinite(s_sum)) invalidate(out, "deviatoric stress", s_sum);
  out.p = p;
  out.cs = c;
  // the time step's P-wave speed with the EOS's fastest (unloading) bulk speed;
  // the viscosity keeps the EOS's c (the paper's sqrt(dSigma/drho) while compacting)
  out.cl = std::sqrt(cdt * cdt + 4.0 * mu / (3.0 * r));

  // what the forces feel: the damaged stress; a dissipative EOS's work of a
  // damaged step is that of the damaged pressure and energy, less the tension
  // energy damage released (the fracture's)
  const double Dn = out.damage;
  if (DMG && Dn > 0.0) {
    Snew *= 1.0 - Dn;
    if (out.eos_process != Eos::NONE) {
      const double so = tension_share(in.pressure, D_old), sn = tension_share(p_eos, Dn);
      out.work_eos = in.mass * irreversible_work(in.rho, so * in.pressure, so * u_old, r, sn * p_eos, sn * u_new) -
          released_bulk;
    }
  }
  const double pf = DMG ? tension_share(p, Dn) * p : p;
  const Eigen::Matrix3d pI = pf * Eigen::Matrix3d::Identity();
  force_stress<C>(scheme, dim, in, Snew, pI, r, consistent_force, out);
  // the stress power of the new state with the rates of the step, V (S:L - p tr G)
  const double tr_continuity = C == Correction::WHOLE ? L.trace() : div;
  out.power = in.mass / r * (Snew.cwiseProduct(D).sum() - pf * tr_continuity);
  if (ART) artificial(scheme, plan, dim, Snew - pI, r, in.moments, out);
}

namespace {
template <bool ART, bool DMG> AtomUpdater for_correction(Correction c)
{
  switch (c) {
    case Correction::OFF: return &update_as<Correction::OFF, ART, DMG>;
    case Correction::RATES: return &update_as<Correction::RATES, ART, DMG>;
    case Correction::CONSISTENT: return &update_as<Correction::CONSISTENT, ART, DMG>;
    case Correction::WHOLE: return &update_as<Correction::WHOLE, ART, DMG>;
    default: return &update_as<Correction::ANGULAR, ART, DMG>;
  }
}
}    // namespace

// (a scene without fracture runs the update without its scaling)
AtomUpdater update_for(const Scheme &scheme, const Plan &plan)
{
  if (plan.damage)
    return plan.artificial ? for_correction<true, true>(scheme.correction)
                           : for_correction<false, true>(scheme.correction);
  return plan.artificial ? for_correction<true, false>(scheme.correction)
                         : for_correction<false, false>(scheme.correction);
}

}    // namespace ssph
