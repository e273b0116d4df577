// SPDX-License-Identifier: GPL-2.0-only
// The registry of material laws (physics/law.h): the key table of the docs is
// the registry's, each law's declared history is what it uses, and a law's
// name stays in its own file, the registry and at most one comment.
#include "physics/law.h"
#include "physics/material.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace {

std::string read(const std::filesystem::path &p)
{
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string lower(std::string s)
{
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

const std::string begin_mark = ".. the key table, generated from the registry of laws";
const std::string end_mark = ".. end of the key table";

}    // namespace

// doc/pair_ssph.rst's table of the material keys is material_key_table():
// every key of every law, its unit, bounds and default.  SSPH_DOC_WRITE=1
// rewrites the doc's table (on purpose, after a law changed).
TEST(Registry, KeyTableIsTheDocs)
{
  const auto path = std::filesystem::path(SSPH_SOURCE_DIR) / "doc" / "pair_ssph.rst";
  std::string doc = read(path);
  const auto a = doc.find(begin_mark);
  ASSERT_NE(a, std::string::npos) << "the table's begin mark in " << path;
  const auto from = doc.find('\n', a) + 1;
  const auto b = doc.find(end_mark, from);
  ASSERT_NE(b, std::string::npos);
  const std::string table = "\n" + ssph::material_key_table() + "\n";
  if (std::getenv("SSPH_DOC_WRITE")) {
    doc.replace(from, b - from, table);
    std::ofstream(path) << doc;
  }
  EXPECT_EQ(doc.substr(from, b - from), table) << "regenerate: SSPH_DOC_WRITE=1 build/unittest/test_physics "
                                                  "--gtest_filter=Registry.KeyTableIsTheDocs";
  // every key of every law is in it
  for (const auto &e : ssph::laws())
    for (const auto &k : e.keys) EXPECT_NE(table.find("``" + k.name + "``"), std::string::npos) << k.name;
}

// Each material of potentials/ builds, and its EOS law's entry is honest: the
// history it declares is all the law writes (slots beyond it keep a
// sentinel through init_state and evaluations over compression and
// tension), its processes are those it reports, and its outputs are finite.
TEST(Registry, LawsUseWhatTheyDeclare)
{
  int materials = 0;
  for (const auto &f : std::filesystem::directory_iterator(std::filesystem::path(SSPH_SOURCE_DIR) / "potentials")) {
    const auto file = ssph::parse_material_file(read(f.path()));
    for (const auto &kv : file.materials) {
      const auto m = ssph::make_material(kv.second);
      ASSERT_NE(m.eos_law, nullptr);
      const int width = m.history_width();
      const double sentinel = -12345.0;
      double state[16];
      std::fill(state, state + 16, sentinel);
      m.eos->init_state(state);
      EXPECT_EQ(m.eos->dissipative(), !m.eos_law->processes.empty()) << kv.first;
      EXPECT_EQ(m.eos_tally.size(), m.eos_law->processes.size()) << kv.first;
      const int nout = width + static_cast<int>(m.eos_law->outputs.size());
      for (double phi : {1.0, 1.5, 3.0, 1.2, 0.8, 0.5, 0.9, 2.0}) {
        double p, c;
        m.eos->evaluate(phi * m.rho0, state, p, c);
        EXPECT_TRUE(std::isfinite(p) && std::isfinite(c)) << kv.first;
        const int k = m.eos->process(state);
        EXPECT_TRUE(k == ssph::Eos::NONE || (k >= 0 && k < static_cast<int>(m.eos_law->processes.size())))
            << kv.first << " process " << k;
        for (int j = 0; j < nout; j++) EXPECT_TRUE(std::isfinite(m.eos->output(j, phi * m.rho0, state)));
      }
      for (int j = width; j < 16; j++) EXPECT_EQ(state[j], sentinel) << kv.first << " slot " << j;
      // an EOS of the internal energy: its history fits the state update's copy of it
      if (m.eos->internal_energy()) {
        EXPECT_LE(width, ssph::Eos::max_energy_history) << kv.first;
        double p, c, dp_de;
        m.eos->evaluate_energy(1.1 * m.rho0, 1e3, state, p, c, dp_de);
        EXPECT_TRUE(std::isfinite(p) && c > 0.0 && std::isfinite(dp_de)) << kv.first;
      }
      materials++;
    }
  }
  EXPECT_GT(materials, 10);
  EXPECT_LE(ssph::max_history_width(), 16);
  // a stress model tallies at most one process (fix ssph's chain)
  for (const auto &e : ssph::laws())
    if (e.kind == ssph::LawKind::STRESS_MODEL) EXPECT_LE(e.processes.size(), 1u) << e.name;
}

// A law's name (a word that is not plain English) stands in at most three
// files under src/: its own unit, the registry, and one comment at most --
// besides the laws built on it, which include its unit (P-alpha on its matrix's).
TEST(Registry, LawNameInAtMostThreeFiles)
{
  const auto src = std::filesystem::path(SSPH_SOURCE_DIR) / "src";
  for (const auto &e : ssph::laws()) {
    if (e.kind == ssph::LawKind::STRESS_MODEL || e.name == "linear" || e.name == "constant") continue;
    std::vector<std::string> files;
    for (const auto &f : std::filesystem::recursive_directory_iterator(src))
      if (f.is_regular_file() && lower(read(f.path())).find(e.name) != std::string::npos) {
        const std::string rel = std::filesystem::relative(f.path(), src).string();
        const bool builds_on = rel.rfind("physics/laws/", 0) == 0 &&
            read(f.path()).find("#include \"" + e.name + ".h\"") != std::string::npos;
        if (!builds_on) files.push_back(rel);
      }
    std::string list;
    for (const auto &f : files) list += " " + f;
    EXPECT_LE(files.size(), 3u) << e.name << ":" << list;
    EXPECT_NE(list.find("physics/registry.cpp"), std::string::npos) << e.name << ":" << list;
  }
}
