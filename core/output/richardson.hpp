// Richardson extrapolation of a quantity computed on three levels of one refinement (a refine sweep,
// docs/sweeps.md): h the lattice spacing or the time step, each level h / r of the one before. With f1 the
// finest, f2 and f3 the next coarser, and f(h) = f0 + C h^p + (higher order),
//   p     = ln((f3 - f2) / (f2 - f1)) / ln r            the observed order
//   f_ext = f1 + (f1 - f2) / (r^p - 1)                  the extrapolated value (h -> 0)
// (Roache 1998, Verification and Validation in Computational Science and Engineering, sec. 5.4).
#pragma once

namespace flapsim {

struct Richardson {
  double order;         // p: NaN unless the differences have one sign (a monotone sequence)
  double extrapolated;  // f_ext: NaN when p is NaN or 0
};

// r > 1. f2 == f1 == f3 (converged to the last bit) gives NaN, as any non-monotone sequence does.
Richardson richardson(double finest, double middle, double coarsest, double ratio);

}  // namespace flapsim
