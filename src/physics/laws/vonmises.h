// SPDX-License-Identifier: GPL-2.0-only
// von Mises plasticity as the first stress model of the chain: the return of
// the trial deviatoric stress to the yield stress Y(rho, p) of the material's
// strength curve, in the form of Benz (1995) or the exact radial return
// (physics/yield.h); its LAMMPS face is fix ssph/vonmises.
#pragma once

#include "../law.h"
#include "../stress_model.h"
#include "../yield.h"

namespace ssph {

class VonMisesModel final : public StressModel {
 public:
  explicit VonMisesModel(VonMisesForm form) : form_(form) {}
  bool acts_on(const Material &mat) const override { return mat.yields(); }
  // state[0]: the factor f of the last return (1: elastic).  With damage D the
  // forces feel (1 - D) S: the limit is on it, the intact S's at Y/(1 - D),
  // and the work is (1 - D) that of the intact return (physics/stress_model.h)
  double apply(StressPoint &at, double *state) const override
  {
    const double intact = 1.0 - at.damage;
    if (!(intact > 0.0)) {    // (failed matter carries no deviator)
      state[0] = 1.0;
      return 0.0;
    }
    const auto ret = von_mises_return(form_, at.S_old, at.S,
                                      at.mat->yield_stress(at.rho, at.p, at.damage) / intact, at.mu, at.rho);
    state[0] = ret.factor;
    if (ret.factor >= 1.0) return 0.0;
    for (int k = 0; k < 6; k++) at.S[k] *= ret.factor;
    return intact * at.mass * ret.work;
  }

 private:
  VonMisesForm form_;
};

inline LawEntry vonmises_law()
{
  LawEntry e;
  e.kind = LawKind::STRESS_MODEL;
  e.name = "vonmises";
  e.summary = "von Mises plasticity (fix ssph/vonmises), after Benz (1995) or the radial return";
  e.history = {{"vmfactor", "", "factor f of the last return, S -> f S (1: elastic)", 1.0, false}};
  e.processes = {{"plastic", "wplastic", "plastic work of the von Mises return"}};
  return e;
}

}    // namespace ssph
