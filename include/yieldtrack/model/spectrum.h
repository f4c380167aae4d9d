// The spectrum of the internal dynamics (IDE_psi): the roots s of the
// characteristic equation
//   F(s) = int_0^A k~(a) exp(-s a) da - 1 = 0.
// s = 0 is a simple root; all others have Re s < 0. Inside a box
// re_min < Re s < re_max, |Im s| < im_max the roots are counted by the
// argument principle and located by Newton's method from subdivided boxes.
// Note (docs/equations.md): the paper prints these s; its trial functions use
// sigma + j omega = -s.
//
// Thread safety: compute_spectrum keeps no state and is safe to call from any thread; the results
// are plain values.
#pragma once

#include <complex>
#include <vector>

#include <yieldtrack/model/equilibrium.h>

namespace yieldtrack {

struct SpectrumOptions {
  double re_min = -10.0;
  double re_max = 1.0;
  double im_max = 40.0;
  double tolerance = 1e-12;  // on |s|
};

struct Spectrum {
  // s = 0 first, then by decreasing real part; conjugates both listed
  // (positive imaginary part first).
  std::vector<std::complex<double>> roots;
  int counted = 0;        // roots in the box by the argument principle
  bool complete = false;  // counted == roots.size()
};

Spectrum compute_spectrum(const Equilibrium& equilibrium, const SpectrumOptions& options = {});

// F(s) + 1 = int k~(a) exp(-s a) da, and its derivative, for tests and tools.
std::complex<double> characteristic_integral(const Equilibrium& equilibrium,
                                             std::complex<double> s);

}  // namespace yieldtrack
