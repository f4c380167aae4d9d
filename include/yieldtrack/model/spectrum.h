// The spectrum of the internal dynamics (IDE_psi): the roots s of the
// characteristic equation
//   F(s) = int_0^A k~(a) exp(-s a) da - 1 = 0.
// s = 0 is a simple root; all others have Re s < 0. Inside a box
// re_min < Re s < re_max, |Im s| < im_max the roots are counted by the
// argument principle and located by Newton's method: first from starts
// spread over the box (when they reach as many distinct roots inside it as
// were counted, those are all of them), else from boxes subdivided until each
// holds one root.
// Note (docs/equations.md): the paper prints these s; its trial functions use
// sigma + j omega = -s.
//
// Thread safety: compute_spectrum keeps no state and is safe to call from any thread; the results
// are plain values.
#pragma once

#include <complex>
#include <optional>
#include <vector>

#include <yieldtrack/model/equilibrium.h>

namespace yieldtrack {

// The search box. Unset bounds scale with the ages where the kernel lives:
// with l = A, or the age below which all but 1e-9 of k~ lies when that is
// less than A/2, the default box is
//   re_min = max(-20/l, -500/A),  re_max = 2/l,  im_max = 80/l
// (the paper's A = 2: -10 < Re s < 1, |Im s| < 40). A model rescaled in age
// by c (A -> cA, mu -> mu/c, k -> k/c) has spectrum s/c, and the default box
// follows it.
struct SpectrumOptions {
  std::optional<double> re_min, re_max, im_max;
  double tolerance = 1e-12;  // on |s|
  bool newton_first = true;  // Newton from starts before subdividing (false: subdivision only)
};

// The box compute_spectrum() searches for these options.
struct SpectrumBox {
  double re_min = 0, re_max = 0, im_max = 0;
};
SpectrumBox spectrum_box(const Equilibrium& equilibrium, const SpectrumOptions& options = {});

struct Spectrum {
  // s = 0 first, then by decreasing real part; conjugates both listed
  // (positive imaginary part first).
  std::vector<std::complex<double>> roots;
  int counted = 0;              // roots in the box by the argument principle
  bool complete = false;        // counted == roots.size()
  SpectrumBox box;              // where they were counted
  bool rightmost_only = false;  // box is the right part of the default box (rightmost_roots)
};

Spectrum compute_spectrum(const Equilibrium& equilibrium, const SpectrumOptions& options = {});

// The roots of the box of `options` with the largest real parts, for the
// spectral gap |Re s1| alone: Newton's method from 16 points finds some
// root r != 0, and only the part Re s > Re r - (re_max - Re r) / 10 of the box
// is searched, as compute_spectrum() searches (argument principle: every root
// in it found). The part left out lies to the left of r, so the rightmost
// non-zero root found is the rightmost of the whole box. When Newton finds no
// root the whole box is searched (rightmost_only false). On the paper's model
// the part holds 3 of the 25 roots and costs a quarter of the whole search.
Spectrum rightmost_roots(const Equilibrium& equilibrium, const SpectrumOptions& options = {});

// F(s) + 1 = int k~(a) exp(-s a) da, and its derivative, for tests and tools.
std::complex<double> characteristic_integral(const Equilibrium& equilibrium,
                                             std::complex<double> s);

}  // namespace yieldtrack
