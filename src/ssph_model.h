// SPDX-License-Identifier: GPL-2.0-only
/* -*- c++ -*- ----------------------------------------------------------
   SSPH plugin: the model of a run, decided once at init
------------------------------------------------------------------------- */

// Everything the passes need of the scene's physics, built in one place
// (build_model) at init from pair ssph's input -- its keywords (the scheme),
// pair_coeff's materials and smoothing lengths -- and read by pair ssph, fix
// ssph, compute ssph/gradient and compute ssph/atom: the scheme, the plan of
// the passes, the materials of the atom types, and per type pair the kernel
// and the constants of the force pass.
#ifndef LMP_SSPH_MODEL_H
#define LMP_SSPH_MODEL_H

#include "physics/kernel.h"
#include "physics/material.h"
#include "physics/scheme.h"
#include "physics/state_update.h"

#include <string>
#include <vector>

namespace LAMMPS_NS {

struct SSPHModel {
  ssph::Scheme scheme;
  ssph::Plan plan;
  ssph::AtomUpdater update = nullptr;    // one atom's state update, compiled for the scheme
  int dim = 3;
  std::vector<ssph::Material> materials;
  std::vector<int> type2mat;    // per atom type: index in materials, -1 = NULL
  std::vector<double> h;        // smoothing length per atom type
  // per type pair (i * ntp1 + j): the kernel of h_ij = (h_i + h_j)/2 and, with
  // the artificial stress, 1 / W(dp)
  int ntp1 = 0;
  std::vector<ssph::CubicSpline> kernel;
  std::vector<double> inv_wdp;
  bool uniform_kernel = false;    // every type pair has the same h: one kernel for all pairs
  // per type pair: h_ij, 1/h_ij and the means of the two materials' viscosity coefficients
  std::vector<double> h_ij, inv_h_ij, alpha_ij, beta_ij;
  // type i's row of a per-type-pair table (entry j: the pair i, j)
  const double *row(const std::vector<double> &table, int itype) const { return &table[itype * ntp1]; }

  // material of an atom type (nullptr if the type is mapped to NULL)
  const ssph::Material *material(int type) const
  {
    return type2mat[type] < 0 ? nullptr : &materials[type2mat[type]];
  }
  const ssph::CubicSpline &kernel_of(int itype, int jtype) const
  {
    return kernel[itype * ntp1 + jtype];
  }
  double inv_wdp_of(int itype, int jtype) const { return inv_wdp[itype * ntp1 + jtype]; }
};

// pair ssph's input: its keywords and pair_coeff's materials and smoothing lengths
struct SSPHModelInput {
  ssph::Scheme scheme;
  std::vector<ssph::MaterialSpec> specs;    // the materials' blocks (built at init with the scheme's moduli)
  std::vector<int> type2mat;                // per atom type: index in specs, -1 = NULL
  std::vector<double> h;                    // smoothing length per atom type
};

// the artificial stress's spacing dp outside the kernel support of the type pair i, j
struct SSPHModelError {
  int i, j;
  double dp, support;
};

// The model of a scene of ntypes atom types in dim dimensions, its type
// pairs those with pair_set[i * (ntypes + 1) + j] (all pairs of mapped types
// without it); throws ssph::MaterialError (a material) or SSPHModelError.
inline SSPHModel build_model(const SSPHModelInput &in, int ntypes, int dim,
                             const std::vector<char> *pair_set = nullptr)
{
  SSPHModel m;
  m.scheme = in.scheme;
  m.type2mat = in.type2mat;
  m.h = in.h;
  m.dim = dim;
  // the materials with the moduli of the scheme's sound speed
  const double stiffness = m.scheme.sound_speed * m.scheme.sound_speed;
  for (const auto &spec : in.specs) m.materials.push_back(ssph::make_material(spec, stiffness));
  bool strength = false;
  for (int t = 1; t <= ntypes; t++)
    if (m.material(t) && m.material(t)->has_strength()) strength = true;
  m.plan = ssph::make_plan(m.scheme, strength);
  for (const auto &mat : m.materials) {
    m.plan.damage = m.plan.damage || mat.fracture;
    m.plan.internal_energy = m.plan.internal_energy || mat.eos->internal_energy();
  }
  m.update = ssph::update_for(m.scheme, m.plan);
  // per type pair (both types mapped to a material): the kernel of h_ij = (h_i + h_j)/2 and the
  // force pass's constants
  const int n = m.ntp1 = ntypes + 1;
  m.kernel.assign(n * n, ssph::CubicSpline(dim, 1.0));
  m.inv_wdp.assign(n * n, 0.0);
  m.h_ij.assign(n * n, 0.0);
  m.inv_h_ij.assign(n * n, 0.0);
  m.alpha_ij.assign(n * n, 0.0);
  m.beta_ij.assign(n * n, 0.0);
  m.uniform_kernel = true;
  for (int i = 1; i <= ntypes; i++)
    for (int j = 1; j <= ntypes; j++) {
      if (m.type2mat[i] < 0 || m.type2mat[j] < 0) continue;
      if (pair_set && !(*pair_set)[i * n + j]) continue;
      if (m.h[i] != m.h[j]) m.uniform_kernel = false;
      const auto &mi = m.materials[m.type2mat[i]], &mj = m.materials[m.type2mat[j]];
      const int k = i * n + j;
      m.h_ij[k] = 0.5 * (m.h[i] + m.h[j]);
      m.inv_h_ij[k] = 1.0 / m.h_ij[k];
      m.alpha_ij[k] = 0.5 * (mi.av_alpha + mj.av_alpha);
      m.beta_ij[k] = 0.5 * (mi.av_beta + mj.av_beta);
      m.kernel[k] = ssph::CubicSpline(dim, m.h_ij[k]);
      if (m.plan.artificial) {
        const double wdp = m.kernel[k].w(m.scheme.as_dp);
        if (!(wdp > 0.0)) throw SSPHModelError{i, j, m.scheme.as_dp, 2.0 * m.h_ij[k]};
        m.inv_wdp[k] = 1.0 / wdp;
      }
    }
  return m;
}

}    // namespace LAMMPS_NS

#endif
