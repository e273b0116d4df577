// SPDX-License-Identifier: GPL-2.0-only
// Material parameter files (potentials/*.ssph) and the materials built from them.
//
// File format: the first line carries "UNITS: <style>" (LAMMPS potential
// file convention); '#' starts a comment; materials are blocks
//   material <name>
//     <key> <value>
//     ...
//   end
// The keys: the material's own (material_keys()) and those of its laws
// (physics/law.h); doc/pair_ssph.rst's table is generated from them.
#pragma once

#include "eos.h"
#include "law.h"
#include "voigt.h"

#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace ssph {

struct MaterialSpec {
  std::string name;
  int line = 0;                                 // line of "material <name>"
  std::map<std::string, std::string> values;    // key -> value text
  std::map<std::string, int> lines;             // key -> line number
};

struct MaterialFile {
  std::string units;    // from the UNITS: tag
  std::map<std::string, MaterialSpec> materials;
};

struct Material {
  std::string name;
  double rho0 = 0.0;
  double mu = 0.0;             // constant shear modulus; 0 = no deviatoric stress
  double shear_ratio = 0.0;    // or mu = shear_ratio * K(rho)
  double av_alpha = 1.0;
  double av_beta = 0.0;
  std::shared_ptr<const Eos> eos;
  std::shared_ptr<const Strength> strength;    // nullptr: no yield limit
  std::shared_ptr<const StressModel> fracture;    // the stress model it chooses; nullptr: none
  const LawEntry *eos_law = nullptr;           // the registry's entries of its laws
  const LawEntry *strength_law = nullptr;      // (nullptr: the EOS's own, or none)
  const LawEntry *fracture_law = nullptr;
  // the ledger tally (an index of ledger_processes()) of each of the EOS's processes
  std::vector<int> eos_tally;

  bool has_strength() const { return mu > 0.0 || shear_ratio > 0.0; }
  double shear_modulus(double rho) const
  {
    return shear_ratio > 0.0 ? shear_ratio * eos->bulk_modulus(rho) : mu;
  }
  // whether the material has a yield limit (a strength law, or one its EOS implies)
  bool yields() const { return strength != nullptr; }
  // von Mises yield stress at density rho, pressure p and damage D; a
  // negative value means "no yield limit"
  double yield_stress(double rho, double p, double damage = 0.0) const
  {
    return strength ? strength->yield_stress(rho, p, damage) : -1.0;
  }
  // width of the EOS's per-atom history (a stress model's is its own)
  int history_width() const { return eos_law ? static_cast<int>(eos_law->history.size()) : 0; }
  // shear energy per unit mass S:S/(4 mu rho) (SS = S:S)
  double specific_shear_energy(double rho, double SS) const
  {
    const double m = shear_modulus(rho);
    return m > 0.0 ? SS / (4.0 * m * rho) : 0.0;
  }
};

// The stored elastic energy of a particle of mass m at density rho with EOS
// history `state`, deviatoric stress S (six values), pressure p and damage D:
// compression m u(rho) and shear m S:S/(4 mu rho), the shear and the tension
// (p < 0) times 1 - D (physics/stress_model.h).  A material whose EOS has the
// specific internal energy e: m e as its bulk energy, no shear energy (e holds
// the work of its stress and its heat).  The one definition of the package:
// fix ssph's global vector and compute ssph/atom energy, ebulk, eshear.
struct ElasticEnergy {
  double bulk, shear;
};
// what damage D leaves of the pressure and of the compression energy at pressure p:
// 1 - D in tension (p < 0), all of it in compression
inline double tension_share(double p, double damage) { return p < 0.0 ? 1.0 - damage : 1.0; }
inline ElasticEnergy elastic_energy(const Material &mat, double m, double rho, const double *state,
                                    const double *S, double p = 0.0, double damage = 0.0, double e = 0.0)
{
  if (mat.eos->internal_energy()) return {m * e, 0.0};
  return {tension_share(p, damage) * m * mat.eos->specific_energy(rho, state),
          (1.0 - damage) * m * mat.specific_shear_energy(rho, 2.0 * second_invariant(S))};
}

class MaterialError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Parse the text of a material file; throws MaterialError with a line number.
MaterialFile parse_material_file(const std::string &text);

// Validate a parsed block and build the material; throws MaterialError.
// stiffness scales the elastic moduli (bulk modulus K or K0, shear modulus;
// a shear_ratio follows K): every elastic wave speed by sqrt(stiffness), the
// strengths unchanged as stresses (pair_style ssph sound_speed).
Material make_material(const MaterialSpec &spec, double stiffness = 1.0);

// The keys of a material block that belong to no law (density, eos,
// strength, shear and viscosity), as the laws declare theirs.
const std::vector<LawKey> &material_keys();

// The names of the per-atom quantities of the laws of a kind (history and
// outputs, each once, in the registry's order).
std::vector<std::string> law_output_names(LawKind kind);

// The widest history of any law of the registry.
int max_history_width();

// The table of every key of a material block (the material's own, then each
// law's in the registry's order) as an rst list-table: doc/pair_ssph.rst's.
std::string material_key_table();

}    // namespace ssph
