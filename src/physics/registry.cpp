// SPDX-License-Identifier: GPL-2.0-only
// The registry of the package's material laws (physics/law.h): one include
// and one line of the list per law.  The order is the order of the key table
// in doc/pair_ssph.rst and of the ledger's process tallies: a new law goes
// last, so that fix ssph's global vector keeps its indices.
#include "law.h"

#include "laws/collins.h"
#include "laws/constant_yield.h"
#include "laws/geretshauser.h"
#include "laws/linear.h"
#include "laws/murnaghan.h"
#include "laws/palpha.h"
#include "laws/rhopower.h"
#include "laws/sirono.h"
#include "laws/tillotson.h"
#include "laws/vonmises.h"
#include "laws/weibull.h"

namespace ssph {

const std::vector<LawEntry> &laws()
{
  static const std::vector<LawEntry> all = {
      linear_law(),
      murnaghan_law(),
      sirono_law(),
      constant_yield_law(),
      rhopower_law(),
      vonmises_law(),
      collins_law(),
      geretshauser_law(),
      weibull_law(),
      tillotson_law(),
      palpha_law(),
  };
  return all;
}

const LawEntry *find_law(LawKind kind, const std::string &name)
{
  for (const auto &e : laws())
    if (e.kind == kind && e.name == name) return &e;
  return nullptr;
}

std::string law_names(LawKind kind)
{
  std::string s;
  for (const auto &e : laws())
    if (e.kind == kind) s += (s.empty() ? "" : ", ") + e.name;
  return s;
}

std::vector<LawProcess> ledger_processes()
{
  std::vector<LawProcess> all;
  for (const auto &e : laws())
    for (const auto &p : e.processes) {
      bool seen = false;
      for (const auto &q : all) seen = seen || q.name == p.name;
      if (!seen) all.push_back(p);
    }
  return all;
}

}    // namespace ssph
