// In-process LAMMPS for the tests: an instance with the plugin loaded, and
// helpers to read per-atom data ordered by atom ID.
#pragma once

#include "atom.h"
#include "input.h"
#include "lammps.h"
#include "library.h"

#include <mpi.h>

#include <sstream>
#include <string>
#include <vector>

namespace ssph_test {

class Lmp {
 public:
  explicit Lmp(MPI_Comm comm = MPI_COMM_WORLD, bool echo = false)
  {
    std::vector<const char *> args = {"ssph_test", "-log", "none", "-nocite"};
    if (!echo) {
      args.push_back("-screen");
      args.push_back("none");
    }
    lmp = new LAMMPS_NS::LAMMPS(args.size(), const_cast<char **>(args.data()), comm);
    // "plugin restore" registers the styles in this instance when an earlier
    // instance of the process already loaded the shared object.
    cmd("plugin load " SSPH_PLUGIN "\nplugin restore");
  }
  ~Lmp() { delete lmp; }
  Lmp(const Lmp &) = delete;
  Lmp &operator=(const Lmp &) = delete;

  // Runs one or several input lines.
  void cmd(const std::string &lines)
  {
    std::istringstream in(lines);
    std::string line;
    while (std::getline(in, line)) lmp->input->one(line);
  }

  // Per-atom quantity ordered by atom ID, gathered to every rank:
  // "x", "v", "f" (3 values) or "c_ID" with ncol columns.
  std::vector<double> gather(const std::string &name, int ncol)
  {
    const auto n = static_cast<std::size_t>(lmp->atom->natoms);
    std::vector<double> data(n * ncol);
    if (name == "x" || name == "v" || name == "f")
      lammps_gather_atoms(lmp, const_cast<char *>(name.c_str()), 1, ncol, data.data());
    else
      lammps_gather(lmp, const_cast<char *>(name.c_str()), 1, ncol, data.data());
    return data;
  }

  double value(const std::string &expr)    // an equal-style expression
  {
    return lammps_get_thermo(lmp, expr.c_str());
  }

  LAMMPS_NS::LAMMPS *lmp;
};

// The message of the LAMMPS error raised by `lines` ("" if none).
inline std::string error_message(Lmp &l, const std::string &lines)
{
  try {
    l.cmd(lines);
  } catch (std::exception &e) {
    return e.what();
  }
  return "";
}

// Common set-up: SI units, the paper's ice without porosity (elastic.ssph),
// an fcc lattice of constant a; h = 1.3 x the nearest-neighbour distance.
inline std::string preamble(double a, const std::string &boundary = "s s s", int dim = 3)
{
  std::ostringstream s;
  s << "units si\ndimension " << dim << "\nboundary " << boundary
    << "\natom_style atomic\natom_modify map array\n"
    << "variable a equal " << a << "\n";
  return s.str();
}

}    // namespace ssph_test
