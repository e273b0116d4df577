// SPDX-License-Identifier: GPL-2.0-only
#include "material.h"


#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

namespace ssph {

namespace {

  std::vector<std::string> split_words(const std::string &line)
  {
    std::vector<std::string> words;
    std::istringstream in(line.substr(0, line.find('#')));
    std::string w;
    while (in >> w) words.push_back(w);
    return words;
  }

  [[noreturn]] void fail(const std::string &what, int line)
  {
    throw MaterialError(line > 0 ? "line " + std::to_string(line) + ": " + what : what);
  }

  double number(const MaterialSpec &spec, const std::string &key)
  {
    const auto &text = spec.values.at(key);
    const int line = spec.lines.at(key);
    std::size_t used = 0;
    double v = 0.0;
    try {
      v = std::stod(text, &used);
    } catch (...) {
      used = 0;
    }
    if (used != text.size() || !std::isfinite(v))
      fail("material " + spec.name + ": " + key + " '" + text + "' is not a number", line);
    return v;
  }

}    // namespace

MaterialFile parse_material_file(const std::string &text)
{
  MaterialFile file;
  std::istringstream in(text);
  std::string line;
  int lineno = 0;
  MaterialSpec *cur = nullptr;
  while (std::getline(in, line)) {
    ++lineno;
    if (lineno == 1) {
      const auto pos = line.find("UNITS:");
      if (pos != std::string::npos) {
        std::istringstream u(line.substr(pos + 6));
        u >> file.units;
      }
    }
    const auto w = split_words(line);
    if (w.empty()) continue;
    if (w[0] == "material") {
      if (cur) fail("'material' inside material " + cur->name + " (missing 'end')", lineno);
      if (w.size() != 2) fail("expected 'material <name>'", lineno);
      if (file.materials.count(w[1])) fail("material " + w[1] + " defined twice", lineno);
      cur = &file.materials[w[1]];
      cur->name = w[1];
      cur->line = lineno;
    } else if (w[0] == "end") {
      if (!cur) fail("'end' outside a material block", lineno);
      if (w.size() != 1) fail("unexpected text after 'end'", lineno);
      cur = nullptr;
    } else {
      if (!cur) fail("'" + w[0] + "' outside a material block", lineno);
      if (w.size() != 2) fail("expected '<key> <value>' in material " + cur->name, lineno);
      if (cur->values.count(w[0]))
        fail("material " + cur->name + ": " + w[0] + " given twice", lineno);
      cur->values[w[0]] = w[1];
      cur->lines[w[0]] = lineno;
    }
  }
  if (cur) fail("material " + cur->name + " has no 'end'", cur->line);
  if (file.units.empty()) fail("the first line must state the unit system as 'UNITS: <style>'", 1);
  return file;
}

// the material's own keys (the laws declare theirs)
const std::vector<LawKey> &material_keys()
{
  static const std::vector<LawKey> keys = {
      {"density", "kg/m^3", LawKey::POSITIVE, required_key, "reference (initial) density :math:`\\rho_0`"},
      {"eos", "", LawKey::ANY, required_key, "the equation of state (a law below)"},
      {"strength", "", LawKey::ANY, 0.0,
       "the strength curve (a law below); default: the one the EOS implies, else the "
       "strength law whose keys are given, else none"},
      {"fracture", "", LawKey::ANY, 0.0, "the fracture model (a law below); default: none"},
      {"shear_modulus", "Pa", LawKey::NON_NEGATIVE, 0.0,
       "constant shear modulus :math:`\\mu`; 0 = no deviatoric stress; not with ``shear_ratio``"},
      {"shear_ratio", "", LawKey::POSITIVE, 0.0,
       ":math:`r` of :math:`\\mu = r\\,K(\\rho)`; not with ``shear_modulus``"},
      {"av_alpha", "", LawKey::NON_NEGATIVE, 1.0, "linear viscosity coefficient :math:`\\alpha`"},
      {"av_beta", "", LawKey::NON_NEGATIVE, 0.0, "quadratic viscosity coefficient :math:`\\beta`"}};
  return keys;
}

namespace {

  const LawKey *key_of(const std::vector<LawKey> &keys, const std::string &name)
  {
    for (const auto &k : keys)
      if (k.name == name) return &k;
    return nullptr;
  }

  // the bounds of a law's keys, and its required keys present
  void check_keys(const MaterialSpec &spec, const std::vector<LawKey> &keys, const std::string &law)
  {
    for (const auto &k : keys) {
      if (!spec.values.count(k.name)) {
        if (k.required())
          fail("material " + spec.name + ": missing '" + k.name + "'" + law, spec.line);
        continue;
      }
      if (k.bound == LawKey::ANY) continue;
      const double v = number(spec, k.name);
      const char *bound = k.bound == LawKey::POSITIVE ? "> 0"
          : k.bound == LawKey::NON_NEGATIVE           ? ">= 0"
                                                      : ">= 1";
      const bool ok = k.bound == LawKey::POSITIVE ? v > 0.0
          : k.bound == LawKey::NON_NEGATIVE       ? v >= 0.0
                                                  : v >= 1.0;
      if (!ok)
        fail("material " + spec.name + ": " + k.name + " must be " + bound, spec.lines.at(k.name));
    }
  }

  // the strength its EOS implies (the porous law's Y(rho))
  class ImpliedStrength final : public Strength {
   public:
    explicit ImpliedStrength(std::shared_ptr<const Eos> eos) : eos_(std::move(eos)) {}
    double yield_stress(double rho, double, double) const override
    {
      return eos_->yield_strength(rho);
    }

   private:
    std::shared_ptr<const Eos> eos_;
  };

}    // namespace

double LawParams::operator()(const std::string &key) const
{
  if (spec_.values.count(key)) return number(spec_, key);
  const LawKey *k = key_of(keys_, key);
  return k ? k->fallback : std::nan("");
}

bool LawParams::given(const std::string &key) const
{
  return spec_.values.count(key) > 0;
}

void LawParams::fail(const std::string &key, const std::string &what) const
{
  const auto it = spec_.lines.find(key);
  ssph::fail("material " + spec_.name + ": " + key + " " + what,
             it != spec_.lines.end() ? it->second : spec_.line);
}

const std::string &LawParams::material() const
{
  return spec_.name;
}

Material make_material(const MaterialSpec &spec, double stiffness)
{
  Material m;
  m.name = spec.name;
  auto has = [&](const std::string &k) {
    return spec.values.count(k) > 0;
  };
  check_keys(spec, material_keys(), "");
  const LawParams own(spec, material_keys());
  m.rho0 = own("density");

  // the equation of state
  const std::string &eos = spec.values.at("eos");
  m.eos_law = find_law(LawKind::EOS, eos);
  if (!m.eos_law)
    fail("material " + spec.name + ": unknown eos '" + eos + "' (" + law_names(LawKind::EOS) + ")",
         spec.lines.at("eos"));
  check_keys(spec, m.eos_law->keys, " (eos " + eos + ")");
  m.eos = m.eos_law->make_eos(LawParams(spec, m.eos_law->keys), m.rho0, stiffness);
  const auto ledger = ledger_processes();
  for (const auto &p : m.eos_law->processes)
    for (std::size_t k = 0; k < ledger.size(); k++)
      if (ledger[k].name == p.name) m.eos_tally.push_back(static_cast<int>(k));

  // the strength curve: the one named, else the EOS's own, else the law whose
  // required keys are all given
  const bool implied = m.eos->yield_strength(m.rho0) >= 0.0;
  if (has("strength")) {
    const std::string &name = spec.values.at("strength");
    m.strength_law = find_law(LawKind::STRENGTH, name);
    if (!m.strength_law)
      fail("material " + spec.name + ": unknown strength '" + name + "' (" +
               law_names(LawKind::STRENGTH) + ")",
           spec.lines.at("strength"));
  } else {
    for (const auto &e : laws()) {
      if (e.kind != LawKind::STRENGTH) continue;
      bool all = true, any = false;
      for (const auto &k : e.keys) {
        all = all && (!k.required() || has(k.name));
        any = any || has(k.name);
      }
      if (!any) continue;
      if (!all)
        for (const auto &k : e.keys)
          if (k.required() && !has(k.name))
            fail("material " + spec.name + ": missing '" + k.name + "' (strength " + e.name + ")",
                 spec.line);
      if (implied)
        fail("material " + spec.name + ": eos " + eos +
                 " implies its yield stress; give 'strength " + e.name + "' to use " + e.name +
                 " instead",
             spec.line);
      if (m.strength_law)
        fail("material " + spec.name + ": the keys of strength " + m.strength_law->name + " and " +
                 e.name + " are given; name one with 'strength'",
             spec.line);
      m.strength_law = &e;
    }
  }
  if (m.strength_law) {
    check_keys(spec, m.strength_law->keys, " (strength " + m.strength_law->name + ")");
    m.strength = m.strength_law->make_strength(LawParams(spec, m.strength_law->keys), *m.eos);
  } else if (implied) {
    m.strength = std::make_shared<ImpliedStrength>(m.eos);
  }

  m.mu = stiffness * own("shear_modulus");
  if (has("shear_ratio")) {
    if (has("shear_modulus"))
      fail("material " + spec.name + ": give shear_modulus or shear_ratio, not both",
           spec.lines.at("shear_ratio"));
    m.shear_ratio = own("shear_ratio");
  }
  if (m.yields() && !m.has_strength())
    fail("material " + spec.name + ": a yield strength needs shear_modulus or shear_ratio",
         spec.line);
  m.av_alpha = own("av_alpha");
  m.av_beta = own("av_beta");
  // the fracture model, last: its builder reads the moduli
  if (has("fracture")) {
    const std::string &name = spec.values.at("fracture");
    m.fracture_law = find_law(LawKind::STRESS_MODEL, name);
    if (!m.fracture_law || !m.fracture_law->make_stress_model) {
      std::string names;
      for (const auto &e : laws())
        if (e.make_stress_model) names += (names.empty() ? "" : ", ") + e.name;
      fail("material " + spec.name + ": unknown fracture '" + name + "' (" + names + ")",
           spec.lines.at("fracture"));
    }
    check_keys(spec, m.fracture_law->keys, " (fracture " + name + ")");
    m.fracture = m.fracture_law->make_stress_model(LawParams(spec, m.fracture_law->keys), m);
  }
  for (const auto &kv : spec.values) {
    const bool known = key_of(material_keys(), kv.first) || key_of(m.eos_law->keys, kv.first) ||
        (m.strength_law && key_of(m.strength_law->keys, kv.first)) ||
        (m.fracture_law && key_of(m.fracture_law->keys, kv.first));
    if (!known)
      fail("material " + spec.name + ": unknown key '" + kv.first + "' for eos " + eos +
               (m.strength_law ? " and strength " + m.strength_law->name : std::string()) +
               (m.fracture_law ? " and fracture " + m.fracture_law->name : std::string()),
           spec.lines.at(kv.first));
  }
  return m;
}

std::vector<std::string> law_output_names(LawKind kind)
{
  std::vector<std::string> all;
  for (const auto &e : laws()) {
    if (e.kind != kind) continue;
    for (const auto *list : {&e.history, &e.outputs})
      for (const auto &q : *list)
        if (std::find(all.begin(), all.end(), q.name) == all.end()) all.push_back(q.name);
  }
  return all;
}

std::string material_key_table()
{
  std::string t = ".. list-table::\n   :header-rows: 1\n   :widths: 18 40 10 20 12\n\n"
                  "   * - key\n     - meaning\n     - units (si)\n     - required, range, default\n"
                  "     - law\n";
  auto row = [&](const LawKey &k, const std::string &law) {
    static const char *bounds[] = {"", "> 0", ":math:`\\ge 0`", ":math:`\\ge 1`"};
    std::ostringstream fallback;
    fallback << k.fallback;
    std::string range = k.required() ? "required" : "optional";
    if (bounds[k.bound][0]) range += std::string(", ") + bounds[k.bound];
    if (!k.required() && k.bound != LawKey::ANY && !(k.bound == LawKey::POSITIVE && k.fallback == 0.0))
      range += ", default " + fallback.str();
    else if (!k.required() && k.bound == LawKey::POSITIVE)
      range += ", no default";
    t += "   * - ``" + k.name + "``\n     - " + k.meaning + "\n     - " +
        (k.unit.empty() ? "none" : k.unit) + "\n     - " + range + "\n     - " + law + "\n";
  };
  for (const auto &k : material_keys()) row(k, "all");
  // a key several laws share with the same meaning (a matrix's of a porosity model) is one row, naming each
  std::vector<std::pair<const LawKey *, std::string>> rows;
  for (const auto &e : laws()) {
    const char *kind = e.kind == LawKind::EOS ? "eos "
        : e.kind == LawKind::STRENGTH         ? "strength "
        : e.make_stress_model                 ? "fracture "
                                              : "";
    for (const auto &k : e.keys) {
      auto it = std::find_if(rows.begin(), rows.end(), [&](const auto &r) {
        return r.first->name == k.name && r.first->meaning == k.meaning && r.first->unit == k.unit &&
            r.first->bound == k.bound && (r.first->required() == k.required()) &&
            (k.required() || r.first->fallback == k.fallback);
      });
      if (it == rows.end())
        rows.emplace_back(&k, kind + e.name);
      else
        it->second += std::string(", ") + kind + e.name;
    }
  }
  for (const auto &r : rows) row(*r.first, r.second);
  return t;
}

int max_history_width()
{
  std::size_t w = 0;
  for (const auto &e : laws())
    if (e.kind == LawKind::EOS) w = std::max(w, e.history.size());
  return static_cast<int>(w);
}

}    // namespace ssph
