/* -*- c++ -*- ----------------------------------------------------------
   SSPH plugin: compute ssph/atom -- per-atom SPH quantities by name
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(ssph/atom,ComputeSSPHAtom);
// clang-format on
#else

#ifndef LMP_COMPUTE_SSPH_ATOM_H
#define LMP_COMPUTE_SSPH_ATOM_H

#include "compute.h"

#include <vector>

namespace LAMMPS_NS {

class ComputeSSPHAtom : public Compute {
 public:
  ComputeSSPHAtom(class LAMMPS *, int, char **);
  ~ComputeSSPHAtom() override;
  void init() override;
  void compute_peratom() override;
  double memory_usage() override;

 private:
  enum Quantity { RHO, PRESSURE, CS, CL, SXX, SYY, SZZ, SXY, SXZ, SYZ, VONMISES, NNEIGH, CORRECTED, DRHO,
                  DSXX, DSYY, DSZZ, DSXY, DSXZ, DSYZ, ENERGY,
                  RHO0P, PHI, BRANCH, SIGMA, TENSILE, YIELD, VMFACTOR, WPLASTIC,
                  RXX, RYY, RZZ, RXY, RXZ, RYZ };
  std::vector<int> which;
  int nmax;
  double *vec;
  double **arr;
  class FixSSPH *fix;
  class PairSSPH *pair;
  class FixSSPHVonMises *plastic;
  double value(int q, int i) const;
};

}    // namespace LAMMPS_NS

#endif
#endif
