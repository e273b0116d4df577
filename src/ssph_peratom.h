// SPDX-License-Identifier: GPL-2.0-only
/* -*- c++ -*- ----------------------------------------------------------
   SSPH plugin: the table of a fix's per-atom arrays
------------------------------------------------------------------------- */

// Each per-atom array of a fix is declared once, with its columns, its
// initial value, where it travels and, for what compute ssph/atom can give,
// the output name of each column and its unit; growing, copying,
// initialising, exchange and restart records, their sizes, the restart
// layout (the names and widths of the restart record's arrays, written with
// the record so that a file of other laws is read by name) and the memory use
// all follow from the table.  Adding an array is one add() line.
#ifndef LMP_SSPH_PERATOM_H
#define LMP_SSPH_PERATOM_H

#include "memory.h"

#include <algorithm>

#include <functional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace LAMMPS_NS {

class SSPHPerAtom {
 public:
  enum : int {
    KEEP = 1,               // belongs to the atom: copied on sort/delete, reset for a new atom
    EXCHANGE = 2 | KEEP,    // migrates with the atom to another rank
    RESTART = 4             // in the restart record (restart arrays must also be EXCHANGE)
  };

  // what compute ssph/atom gives of an array: one output name per column
  // (empty: none) and their unit in units si ("" = dimensionless), or one
  // unit per column
  struct Output {
    Output() = default;
    Output(std::vector<std::string> names_, std::string unit_, std::vector<std::string> units_ = {})
        : names(std::move(names_)), unit(std::move(unit_)), units(std::move(units_))
    {
    }
    std::vector<std::string> names;
    std::string unit;
    std::vector<std::string> units;
  };

  void add(double *&v, const std::string &name, int flags, double init = 0.0, Output out = {})
  {
    push(&v, nullptr, nullptr, 1, name, flags, init, std::move(out));
  }
  void add(double **&a, int cols, const std::string &name, int flags, double init = 0.0,
           Output out = {})
  {
    push(nullptr, &a, nullptr, cols, name, flags, init, std::move(out));
  }
  void add(int *&v, const std::string &name, int flags, int init = 0, Output out = {})
  {
    push(nullptr, nullptr, &v, 1, name, flags, init, std::move(out));
  }

  // An array only some scenes use (the artificial stress, the history and
  // tallies of laws) is switched off at init when the scene has no use for
  // it: it holds no memory and is skipped.  cols > 0 sets the width of an
  // array of columns: a wider one keeps its columns, the new ones start at
  // their initial value.  Returns the columns kept: -1 for an array left as
  // it was, 0 for one started afresh (or switched off).
  int use(const std::string &name, bool on, Memory *memory, int cols = 0)
  {
    for (auto &f : fields)
      if (f.name == name) {
        const bool width = on && f.darr && cols > 0 && cols != f.cols;
        if (f.on == on && !width) return -1;
        if (width && f.on) {    // the columns both widths have are kept
          const int keep = std::min(cols, f.cols);
          double **old = *f.darr;
          *f.darr = nullptr;
          f.cols = cols;
          grow(memory, f, 0, nsize);
          for (int i = 0; i < nsize; i++)
            for (int k = 0; k < keep; k++) (*f.darr)[i][k] = old[i][k];
          memory->destroy(old);
          return keep;
        }
        if (f.on) destroy(memory, f);
        f.on = on;
        if (cols > 0 && f.darr) f.cols = cols;
        if (on) grow(memory, f, 0, nsize);
        return 0;
      }
    return -1;
  }
  bool on(const std::string &name) const
  {
    for (const auto &f : fields)
      if (f.name == name) return f.on;
    return false;
  }

  // grow every array to nmax atoms; entries from the old size on get their initial value
  void grow(Memory *memory, int nmax)
  {
    for (auto &f : fields) grow(memory, f, nsize, nmax);
    if (nmax > nsize) nsize = nmax;
  }
  void destroy(Memory *memory)
  {
    for (auto &f : fields) destroy(memory, f);
  }
  void copy(int i, int j) const
  {
    for (const auto &f : fields)
      if (f.on && (f.flags & KEEP)) {
        if (f.dvec)
          (*f.dvec)[j] = (*f.dvec)[i];
        else if (f.darr)
          for (int k = 0; k < f.cols; k++) (*f.darr)[j][k] = (*f.darr)[i][k];
        else
          (*f.ivec)[j] = (*f.ivec)[i];
      }
  }
  // a new atom: what belongs to it takes its initial value
  void set(int i) const
  {
    for (const auto &f : fields)
      if (f.on && (f.flags & KEEP)) reset(f, i);
  }
  // values per atom in the records of the arrays that have all bits of `flag`
  int size(int flag) const
  {
    int n = 0;
    for (const auto &f : fields)
      if (in(f, flag)) n += f.cols;
    return n;
  }
  // the most values per atom the arrays of `flag` can hold, each at its widest
  int maxsize(int flag, int widest) const
  {
    int n = 0;
    for (const auto &f : fields)
      if ((f.flags & flag) == flag) n += std::max(f.cols, f.darr ? widest : 1);
    return n;
  }
  int pack(int flag, int i, double *buf) const
  {
    int m = 0;
    for (const auto &f : fields)
      if (in(f, flag)) {
        if (f.dvec)
          buf[m++] = (*f.dvec)[i];
        else if (f.darr)
          for (int k = 0; k < f.cols; k++) buf[m++] = (*f.darr)[i][k];
        else
          buf[m++] = (*f.ivec)[i];
      }
    return m;
  }
  int unpack(int flag, int i, const double *buf) const
  {
    int m = 0;
    for (const auto &f : fields)
      if (in(f, flag)) {
        if (f.dvec)
          (*f.dvec)[i] = buf[m++];
        else if (f.darr)
          for (int k = 0; k < f.cols; k++) (*f.darr)[i][k] = buf[m++];
        else
          (*f.ivec)[i] = static_cast<int>(buf[m++]);
      }
    return m;
  }
  // The layout of the records of `flag`: "name cols" of each array, in order.
  std::string layout(int flag) const
  {
    std::string s;
    for (const auto &f : fields)
      if (in(f, flag)) s += (s.empty() ? "" : " ") + f.name + " " + std::to_string(f.cols);
    return s;
  }
  struct Entry {
    std::string name;
    int cols;
  };
  static std::vector<Entry> parse_layout(const std::string &text)
  {
    std::vector<Entry> out;
    std::istringstream in(text);
    Entry e;
    while (in >> e.name >> e.cols) out.push_back(e);
    return out;
  }
  // A record of another layout: the arrays of the same name and width are
  // read, the rest of the record skipped; what the file has and the table
  // lacks (or holds at another width), and what the table has and the file
  // lacks, are named in `dropped` and `missing` (those keep their initial value).
  int unpack_layout(const std::vector<Entry> &file, int flag, int i, const double *buf) const
  {
    int m = 0;
    for (const auto &e : file) {
      const Field *f = find(e.name);
      if (f && in(*f, flag) && f->cols == e.cols) {
        if (f->dvec)
          (*f->dvec)[i] = buf[m];
        else if (f->darr)
          for (int k = 0; k < f->cols; k++) (*f->darr)[i][k] = buf[m + k];
        else
          (*f->ivec)[i] = static_cast<int>(buf[m]);
      }
      m += e.cols;
    }
    return m;
  }
  void compare_layout(const std::vector<Entry> &file, int flag, std::string &dropped,
                      std::string &missing) const
  {
    dropped.clear();
    missing.clear();
    for (const auto &e : file) {
      const Field *f = find(e.name);
      if (!f || !in(*f, flag))
        dropped += " " + e.name;
      else if (f->cols != e.cols)
        dropped += " " + e.name + " (" + std::to_string(e.cols) + " values, here " +
            std::to_string(f->cols) + ")";
    }
    for (const auto &f : fields) {
      if (!in(f, flag)) continue;
      bool there = false;
      for (const auto &e : file) there = there || e.name == f.name;
      if (!there) missing += " " + f.name;
    }
  }

  // The outputs of the table: one per named column, read at the call (the
  // arrays move as atoms are added); an array switched off gives 0.
  struct Column {
    std::string name, unit, array;    // the output, its unit and the array it is of
    std::function<double(int)> value;
  };
  std::vector<Column> columns() const
  {
    std::vector<Column> out;
    for (const auto &f : fields)
      for (std::size_t k = 0; k < f.out.names.size(); k++) {
        if (f.out.names[k].empty()) continue;
        const Field *fp = &f;
        const int c = static_cast<int>(k);
        const auto &unit = k < f.out.units.size() ? f.out.units[k] : f.out.unit;
        out.push_back({f.out.names[k], unit, f.name, [fp, c](int i) {
                         if (!fp->on) return 0.0;
                         if (fp->dvec) return (*fp->dvec)[i];
                         if (fp->darr) return (*fp->darr)[i][c];
                         return static_cast<double>((*fp->ivec)[i]);
                       }});
      }
    return out;
  }

  double bytes(int nmax) const
  {
    double b = 0.0;
    for (const auto &f : fields)
      if (f.on) b += (double) nmax * f.cols * (f.ivec ? sizeof(int) : sizeof(double));
    return b;
  }

 private:
  struct Field {
    double **dvec;
    double ***darr;
    int **ivec;
    int cols;
    std::string name;
    int flags;
    double init;
    bool on;
    Output out;
  };
  std::vector<Field> fields;
  int nsize = 0;

  void push(double **dv, double ***da, int **iv, int cols, const std::string &name, int flags,
            double init, Output out)
  {
    if (dv) *dv = nullptr;
    if (da) *da = nullptr;
    if (iv) *iv = nullptr;
    fields.push_back({dv, da, iv, cols, name, flags, init, true, std::move(out)});
  }
  const Field *find(const std::string &name) const
  {
    for (const auto &f : fields)
      if (f.name == name) return &f;
    return nullptr;
  }
  static bool in(const Field &f, int flag)
  {
    return f.on && (f.flags & flag) == flag;
  }
  // entries from `from` on get their initial value
  static void grow(Memory *memory, Field &f, int from, int nmax)
  {
    if (!f.on || nmax <= 0) return;
    if (f.dvec)
      memory->grow(*f.dvec, nmax, f.name.c_str());
    else if (f.darr)
      memory->grow(*f.darr, nmax, f.cols, f.name.c_str());
    else
      memory->grow(*f.ivec, nmax, f.name.c_str());
    for (int i = from; i < nmax; i++) reset(f, i);
  }
  static void destroy(Memory *memory, Field &f)
  {
    if (f.dvec)
      memory->destroy(*f.dvec);
    else if (f.darr)
      memory->destroy(*f.darr);
    else
      memory->destroy(*f.ivec);
  }
  static void reset(const Field &f, int i)
  {
    if (f.dvec)
      (*f.dvec)[i] = f.init;
    else if (f.darr)
      for (int k = 0; k < f.cols; k++) (*f.darr)[i][k] = f.init;
    else
      (*f.ivec)[i] = static_cast<int>(f.init);
  }
};

}    // namespace LAMMPS_NS

#endif
