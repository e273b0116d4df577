// SPDX-License-Identifier: GPL-2.0-only
// The registry of material laws.  A law (an equation of state, a strength
// curve, a stress model of the chain) is one file under physics/laws/ that
// declares itself in one LawEntry: its name, its material keys with their
// units, bounds and defaults, its per-atom history and outputs (name, unit),
// its dissipative processes (each a tally of the energy ledger and a per-atom
// work), its reference, and the function that builds it from a material
// block.  physics/registry.cpp lists the entries; make_material, the key
// table of doc/pair_ssph.rst, fix ssph's state and ledger and compute
// ssph/atom's outputs all read them.
#pragma once

#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace ssph {

class Eos;
class Strength;
class StressModel;
struct MaterialSpec;
struct Material;

enum class LawKind { EOS, STRENGTH, STRESS_MODEL };

// a material key of a law: what a line "<name> <value>" of a material block means
struct LawKey {
  enum Bound { ANY, POSITIVE, NON_NEGATIVE, AT_LEAST_ONE };
  std::string name;
  std::string unit;      // in units si ("" = dimensionless); other styles: the same quantity
  Bound bound;
  double fallback;       // the default; NaN: the key is required
  std::string meaning;
  bool required() const { return std::isnan(fallback); }
};
inline constexpr double required_key = std::numeric_limits<double>::quiet_NaN();

// a per-atom quantity: history a law carries, or an output compute ssph/atom can give
struct LawQuantity {
  std::string name;
  std::string unit;    // in units si
  std::string meaning;
  double init = 0.0;      // its value for a new atom (a stress model's state)
  bool restart = true;    // kept in restart files (false: the value of the last step only)
};

// an irreversible process of a law: its tally of fix ssph's ledger and its
// per-atom work (an output of compute ssph/atom, an energy)
struct LawProcess {
  std::string name;        // the ledger's name of the process
  std::string per_atom;    // the per-atom work's output name
  std::string meaning;
};

// the keys of a material block for a law's builder, read as numbers (their
// bounds already checked against the law's LawKey table)
class LawParams {
 public:
  LawParams(const MaterialSpec &spec, const std::vector<LawKey> &keys) : spec_(spec), keys_(keys) {}
  double operator()(const std::string &key) const;    // the value, or the key's default
  bool given(const std::string &key) const;
  [[noreturn]] void fail(const std::string &key, const std::string &what) const;
  const std::string &material() const;

 private:
  const MaterialSpec &spec_;
  const std::vector<LawKey> &keys_;
};

struct LawEntry {
  LawKind kind;
  std::string name;         // the value of the material's key (eos <name>, strength <name>)
  std::string summary;      // one line: the law and its source
  std::string reference;    // BibTeX of its source for LAMMPS's citation reminder ("" = none)
  std::vector<LawKey> keys;
  std::vector<LawQuantity> history;    // per-atom history (its width), in order
  std::vector<LawQuantity> outputs;    // further per-atom outputs, in order
  std::vector<LawProcess> processes;
  // the builder of an EOS: its parameters, the reference density and the
  // stiffness factor of the elastic moduli (pair_style ssph sound_speed)
  std::function<std::shared_ptr<const Eos>(const LawParams &, double rho0, double stiffness)>
      make_eos;
  // the builder of a strength curve, given the material's EOS
  std::function<std::shared_ptr<const Strength>(const LawParams &, const Eos &)> make_strength;
  // the builder of a stress model a material chooses (key fracture), given the
  // material built so far (its EOS and moduli); stress models without one are
  // chosen by a fix (their face, fix ssph/vonmises)
  std::function<std::shared_ptr<const StressModel>(const LawParams &, const Material &)> make_stress_model;
};

// every law of the package, in the registry's order (physics/registry.cpp)
const std::vector<LawEntry> &laws();
// the law of a kind by name; nullptr if there is none
const LawEntry *find_law(LawKind kind, const std::string &name);
// the names of the laws of a kind, separated by ", "
std::string law_names(LawKind kind);
// every process of the registry's laws, each name once, in the registry's order:
// the tallies of fix ssph's ledger
std::vector<LawProcess> ledger_processes();

}    // namespace ssph
