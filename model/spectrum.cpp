// Roots of F(s) = int_0^A k~(a) e^{-s a} da - 1 in a box (IDE_psi).
//
// F is entire, so the number of roots inside a closed contour is the winding
// number of F along it (argument principle). The winding along each edge is
// accumulated adaptively: a segment is accepted when its two halves each turn
// the argument by less than pi/4 and agree with the whole, otherwise it is
// halved. A contour that passes (numerically) through a root is rejected and
// the caller moves it. Boxes are halved until each holds at most one root;
// that root is found by Newton's method (F' = -int a k~ e^{-s a}) from the
// contour's own estimate (1/2 pi i) oint z F'/F dz (else from the box centre)
// and accepted only if it lies in its box. F is a weighted sum of
// exponentials over the equilibrium's quadrature nodes, so each evaluation is
// one pass over the nodes.
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <optional>
#include <vector>

#include <yieldtrack/model/errors.h>
#include <yieldtrack/model/quadrature.h>
#include <yieldtrack/model/spectrum.h>

namespace yieldtrack {

namespace {

using Complex = std::complex<double>;

struct Box {
  double re0, re1, im0, im1;
  Complex centre() const { return {0.5 * (re0 + re1), 0.5 * (im0 + im1)}; }
  bool contains(Complex s, double margin) const {
    return s.real() > re0 - margin && s.real() < re1 + margin && s.imag() > im0 - margin &&
           s.imag() < im1 + margin;
  }
};

// F(s) and F'(s) from nodes a_i and weights c_i = w_i k~(a_i). A node of
// panel j is a_i = o_j + d_k (o_j the panel's centre), so that
// e^{-s a_i} = e^{-s o_j} e^{-s d_k}: panels of equal width share the d_k, and
// one evaluation costs one complex exponential per panel and per offset of a
// width instead of one per node; the offsets come in pairs +-d (Gauss nodes),
// and e^{s d} = 1 / e^{-s d} halves the exponentials of the offsets.
class Characteristic {
 public:
  Characteristic(const QuadratureRule& rule, Eigen::ArrayXd weights)
      : a_(rule.nodes.array()), c_(std::move(weights)) {
    const bool panels = rule.points > 0 && rule.panel_count() * rule.points == a_.size();
    const int points = panels ? rule.points : 1, count = static_cast<int>(a_.size()) / points;
    for (int j = 0; j < count; ++j) {
      double lo = panels ? rule.edges[j] : a_[j], hi = panels ? rule.edges[j + 1] : a_[j];
      double centre = 0.5 * (lo + hi), width = hi - lo;
      auto same = [&](const Group& g) { return std::abs(g.width - width) <= 1e-14 * width; };
      auto group = std::find_if(groups_.begin(), groups_.end(), same);
      if (group == groups_.end()) {
        Group g{width, Eigen::ArrayXd(points), {}, true};
        for (int k = 0; k < points; ++k) g.offsets[k] = a_[j * points + k] - centre;
        for (int k = 0; k < points; ++k)
          g.symmetric = g.symmetric && std::abs(g.offsets[k] + g.offsets[points - 1 - k]) <=
                                           1e-14 * std::max(width, 1.0);
        groups_.push_back(std::move(g));
        group = groups_.end() - 1;
      }
      group->panels.push_back({j * points, centre});
    }
    max_points_ = points;
  }

  Complex value(Complex s) const {
    Complex sum = 0.0;
    for (Eigen::Index i = 0; i < a_.size(); ++i) sum += c_[i] * std::exp(-s * a_[i]);
    return sum - 1.0;
  }
  // F(s), F'(s) and the size of the terms sum |c_i e^{-s a_i}| in one pass.
  std::pair<Complex, Complex> value_and_slope(Complex s, double* size = nullptr) const {
    double re = 0.0, im = 0.0, dre = 0.0, dim = 0.0, total = 0.0;
    std::array<double, 3 * kMostPoints> fixed;
    std::vector<double> scratch(max_points_ > kMostPoints ? 3 * max_points_ : 0);
    double* cr = max_points_ > kMostPoints ? scratch.data() : fixed.data();
    double *ci = cr + max_points_, *cm = ci + max_points_;
    for (const Group& g : groups_) {
      const Eigen::Index points = g.offsets.size();
      for (Eigen::Index k = 0; k < points; ++k) {
        const Eigen::Index mirror = points - 1 - k;
        if (g.symmetric && mirror < k) {  // e^{s d} = 1 / e^{-s d}
          const double inverse = 1.0 / cm[mirror];
          cr[k] = cr[mirror] * inverse * inverse;
          ci[k] = -ci[mirror] * inverse * inverse;
          cm[k] = inverse;
        } else {
          exponential(s, g.offsets[k], cr[k], ci[k], cm[k]);
        }
      }
      for (const Panel& panel : g.panels) {
        double pr, pi, pm;
        exponential(s, panel.centre, pr, pi, pm);
        for (Eigen::Index k = 0; k < points; ++k) {
          const Eigen::Index i = panel.first + k;
          const double tr = c_[i] * (pr * cr[k] - pi * ci[k]);
          const double ti = c_[i] * (pr * ci[k] + pi * cr[k]);
          re += tr, im += ti;
          dre -= a_[i] * tr, dim -= a_[i] * ti;
          total += std::abs(c_[i]) * pm * cm[k];
        }
      }
    }
    if (size) *size = 1.0 + total;
    return {Complex(re - 1.0, im), Complex(dre, dim)};
  }

 private:
  struct Panel {
    Eigen::Index first;  // index of its first node
    double centre;
  };
  struct Group {  // panels of one width
    double width;
    Eigen::ArrayXd offsets;
    std::vector<Panel> panels;
    bool symmetric;  // offsets[points - 1 - k] = -offsets[k] (Gauss nodes)
  };
  static constexpr Eigen::Index kMostPoints = kMostGaussPoints;  // of the rules
  // e^{-s x} = (re, im), |e^{-s x}| = magnitude.
  static void exponential(Complex s, double x, double& re, double& im, double& magnitude) {
    magnitude = std::exp(-s.real() * x);
    const double angle = s.imag() * x;
    re = magnitude * std::cos(angle);
    im = -magnitude * std::sin(angle);
  }

  Eigen::ArrayXd a_, c_;
  std::vector<Group> groups_;
  Eigen::Index max_points_ = 1;
};

struct Sample {
  Complex z, f, df;
};
// Samples along a line, endpoints included; between consecutive samples the
// argument of F turns by less than 1 rad (checked), so the principal values
// of arg(F_{i+1}/F_i) add up to the true change.
using Path = std::vector<Sample>;

struct NearRoot {};  // a path passed (numerically) through a root

class Sampler {
 public:
  Sampler(const Characteristic& f, double max_step) : f_(f), max_step_(max_step) {}

  Sample at(Complex z) {
    ++evaluations_;
    double size = 0.0;
    auto [value, slope] = f_.value_and_slope(z, &size);
    if (!std::isfinite(value.real()) || !std::isfinite(value.imag()))
      throw NumericalError("spectrum: F(s) is not finite at s = " + format_number(z.real()) +
                           (z.imag() < 0 ? " - " : " + ") + format_number(std::abs(z.imag())) +
                           "j");
    if (std::abs(value) < 1e-9 * size) throw NearRoot{};
    return {z, value, slope};
  }

  // From `start` to z1 (both included); the step follows |F'/F|.
  Path path(const Sample& start, Complex z1) {
    Path samples{start};
    const Complex direction = z1 - start.z;
    const double length = std::abs(direction);
    double t = 0.0;
    while (t < length) {
      const Sample& here = samples.back();
      const double rate = std::abs(here.df / here.f);
      double h = std::min({max_step_, 1.0 / std::max(rate, 1e-300), length - t});
      for (;;) {
        const double next_t = t + h >= length * (1 - 1e-14) ? length : t + h;
        const Complex z = next_t == length ? z1 : start.z + direction * (next_t / length);
        Sample next = at(z);
        const double turn = std::abs(std::arg(next.f / here.f));
        const double predicted = std::abs(next.df / next.f) * (next_t - t);
        if (turn < 1.2 && predicted < 2.0) {
          samples.push_back(next);
          t = next_t;
          break;
        }
        h /= 3;
        if (h < 1e-12 * std::max(1.0, length)) throw NearRoot{};
      }
    }
    return samples;
  }

  long evaluations() const { return evaluations_; }

 private:
  const Characteristic& f_;
  double max_step_;
  long evaluations_ = 0;
};

double turning(const Path& path) {
  double total = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) total += std::arg(path[i].f / path[i - 1].f);
  return total;
}

Path reversed(Path path) {
  std::reverse(path.begin(), path.end());
  return path;
}

// Splits a path at `cut` (on its line): the part up to cut, the part from cut.
std::pair<Path, Path> split(const Path& path, const Sample& cut, Sampler& sampler) {
  const Complex z0 = path.front().z, direction = path.back().z - z0;
  auto position = [&](Complex z) { return std::real((z - z0) / direction); };
  const double t = position(cut.z);
  std::size_t i = 0;
  while (i + 2 < path.size() && position(path[i + 1].z) <= t) ++i;
  Path first(path.begin(), path.begin() + static_cast<std::ptrdiff_t>(i) + 1);
  Path gap = sampler.path(first.back(), cut.z);
  gap.back() = cut;
  first.insert(first.end(), gap.begin() + 1, gap.end());
  Path second = sampler.path(cut, path[i + 1].z);
  second.back() = path[i + 1];
  second.insert(second.end(), path.begin() + static_cast<std::ptrdiff_t>(i) + 2, path.end());
  return {first, second};
}

// A box with its sampled boundary: bottom, right, top, left, counterclockwise.
struct Region {
  Box box;
  std::array<Path, 4> edges;
  int count() const {
    double total = 0.0;
    for (const auto& edge : edges) total += turning(edge);
    const double turns = total / (2 * std::numbers::pi);
    const double rounded = std::round(turns);
    if (std::abs(turns - rounded) > 1e-6 || rounded < 0)
      throw NumericalError("spectrum: winding number " + format_number(turns) +
                           " is not a non-negative integer");
    return static_cast<int>(rounded);
  }
  // The root when the region holds exactly one: (1/2 pi i) oint z F'/F dz, with
  // int z d(ln F) over each step taken as its midpoint times ln(F_{i+1}/F_i).
  Complex root_estimate() const {
    Complex total = 0.0;
    for (const auto& edge : edges)
      for (std::size_t i = 1; i < edge.size(); ++i)
        total += 0.5 * (edge[i].z + edge[i - 1].z) * std::log(edge[i].f / edge[i - 1].f);
    return total / Complex(0.0, 2 * std::numbers::pi);
  }
};

Region outer_region(const Box& box, Sampler& sampler) {
  const Sample c00 = sampler.at({box.re0, box.im0}), c10 = sampler.at({box.re1, box.im0}),
               c11 = sampler.at({box.re1, box.im1}), c01 = sampler.at({box.re0, box.im1});
  Region region{box, {}};
  region.edges[0] = sampler.path(c00, c10.z);
  region.edges[1] = sampler.path(c10, c11.z);
  region.edges[2] = sampler.path(c11, c01.z);
  region.edges[3] = sampler.path(c01, c00.z);
  return region;
}

Path conjugated(Path path) {
  for (auto& sample : path)
    sample = {std::conj(sample.z), std::conj(sample.f), std::conj(sample.df)};
  return path;
}

// F(conj s) = conj F(s): the roots below the real axis mirror those above.
// The box splits into the upper part U = [re0, re1] x [delta, im1] and the
// strip |Im s| <= delta around the real axis; the strip's lower edge is the
// mirror image of U's lower edge, so the lower half is never sampled.
std::pair<Region, Region> symmetric_regions(const Box& box, double delta, Sampler& sampler) {
  Region upper = outer_region({box.re0, box.re1, delta, box.im1}, sampler);
  const Path& cut = upper.edges[0];  // (re0, delta) -> (re1, delta)
  Region strip{{box.re0, box.re1, -delta, delta}, {}};
  strip.edges[0] = conjugated(cut);
  strip.edges[1] = sampler.path(strip.edges[0].back(), cut.back().z);
  strip.edges[1].back() = cut.back();
  strip.edges[2] = reversed(cut);
  strip.edges[3] = sampler.path(cut.front(), std::conj(cut.front().z));
  strip.edges[3].back() = strip.edges[0].front();
  return {upper, strip};
}

// Cuts a region at `fraction` of its longer side (horizontal cut when taller).
std::pair<Region, Region> cut_region(const Region& r, double fraction, Sampler& sampler) {
  const Box& b = r.box;
  Region first = r, second = r;
  if (b.im1 - b.im0 >= b.re1 - b.re0) {
    const double y = b.im0 + fraction * (b.im1 - b.im0);
    const Sample right = sampler.at({b.re1, y}), left = sampler.at({b.re0, y});
    auto [right_low, right_high] = split(r.edges[1], right, sampler);
    auto [left_high, left_low] = split(r.edges[3], left, sampler);
    Path line = sampler.path(right, left.z);
    line.back() = left;
    first.box.im1 = y, second.box.im0 = y;
    first.edges = {r.edges[0], right_low, line, left_low};
    second.edges = {reversed(line), right_high, r.edges[2], left_high};
  } else {
    const double x = b.re0 + fraction * (b.re1 - b.re0);
    const Sample bottom = sampler.at({x, b.im0}), top = sampler.at({x, b.im1});
    auto [bottom_left, bottom_right] = split(r.edges[0], bottom, sampler);
    auto [top_right, top_left] = split(r.edges[2], top, sampler);
    Path line = sampler.path(bottom, top.z);
    line.back() = top;
    first.box.re1 = x, second.box.re0 = x;
    first.edges = {bottom_left, line, top_left, r.edges[3]};
    second.edges = {bottom_right, r.edges[1], top_right, reversed(line)};
  }
  return {first, second};
}

// Newton's method from s, abandoned when an iterate leaves `reach` (not
// finite, by default) or after `steps` steps.
std::optional<Complex> newton(const Characteristic& f, Complex s, double tolerance,
                              const Box& reach = {-HUGE_VAL, HUGE_VAL, -HUGE_VAL, HUGE_VAL},
                              int steps = 60) {
  for (int iteration = 0; iteration < steps; ++iteration) {
    auto [value, slope] = f.value_and_slope(s);
    if (slope == 0.0) return std::nullopt;
    const Complex step = value / slope;
    s -= step;
    if (!std::isfinite(s.real()) || !std::isfinite(s.imag()) || !reach.contains(s, 0.0))
      return std::nullopt;
    if (std::abs(step) <= tolerance * std::max(1.0, std::abs(s))) return s;
  }
  return std::nullopt;
}

// Two Newton limits within 1e-8 (relative) of each other are one root.
bool same_root(Complex s, Complex t) { return std::abs(s - t) < 1e-8 * std::max(1.0, std::abs(s)); }

class Finder {
 public:
  Finder(const Characteristic& f, Sampler& sampler, double tolerance)
      : f_(f), sampler_(sampler), tolerance_(tolerance) {}

  void solve(const Region& region, int count, int depth) {
    if (count <= 0) return;
    const Box& box = region.box;
    const double width = box.re1 - box.re0, height = box.im1 - box.im0;
    if (count == 1) {  // Newton from the contour's estimate of the root, else from the centre
      for (Complex start : {region.root_estimate(), box.centre()}) {
        if (auto s = newton(f_, start, tolerance_);
            s && box.contains(*s, 1e-9 * std::max(width, height))) {
          roots_.push_back(*s);
          return;
        }
      }
    }
    if (depth > 60 || std::max(width, height) < 1e-9) {
      // A cluster (or multiple root) too tight to separate: keep one estimate.
      if (auto s = newton(f_, box.centre(), tolerance_)) roots_.push_back(*s);
      return;
    }
    for (double fraction : {0.5 + 0.0317, 0.5 - 0.0583, 0.5 + 0.1129, 0.5 - 0.1371, 0.5}) {
      std::optional<std::pair<Region, Region>> parts;
      try {
        parts = cut_region(region, fraction, sampler_);
      } catch (const NearRoot&) {
        continue;  // the cut passes through a root: cut elsewhere
      }
      const int first = parts->first.count(), second = parts->second.count();
      if (first + second != count) continue;
      solve(parts->first, first, depth + 1);
      solve(parts->second, second, depth + 1);
      return;
    }
    throw NumericalError("spectrum: could not split a box around a root cluster near " +
                         format_number(box.centre().real()) + " + " +
                         format_number(box.centre().imag()) + "j");
  }

  std::vector<Complex>& roots() { return roots_; }

 private:
  const Characteristic& f_;
  Sampler& sampler_;
  double tolerance_;
  std::vector<Complex> roots_;
};

// The box grown by its own width and height on every side.
Box enlarged(const Box& box) {
  const double width = box.re1 - box.re0, height = box.im1 - box.im0;
  return {box.re0 - width, box.re1 + width, box.im0 - height, box.im1 + height};
}

// Newton's method from a spread start, abandoned as soon as an iterate leaves
// the enlarged box (a run that wanders off costs a few steps, not sixty, nor
// the slow sines and cosines of huge arguments) or after 40 steps.
std::optional<Complex> newton_within(const Characteristic& f, Complex s, const Box& reach,
                                     double tolerance) {
  return newton(f, s, tolerance, reach, 40);
}

// Roots in `box` by Newton's method before any subdivision. Starts lie on
// rows `spacing` apart in Im (a quarter of the spacing 2 pi / l of the roots
// of an exponential sum over ages [0, l]). First up the box's middle, each
// root found giving the next start by extrapolating the last two (the roots
// of a renewal kernel lie on chains, evenly spaced far from the real axis),
// a row higher where no new root is reached; then five starts per row across
// the box.
// A run that leaves the box (enlarged by its own size) is abandoned. The starts
// run until as many distinct roots strictly inside the box as the argument
// principle counted there have been found; then those are all of them (two
// different limits of Newton's method are two roots, and the count includes
// multiplicities), and the box need not be subdivided. Returns nothing when
// the starts find fewer.
std::optional<std::vector<Complex>> newton_sweep(const Characteristic& f, const Box& box, int count,
                                                 double spacing, double tolerance) {
  std::vector<Complex> found;
  if (count <= 0) return found;
  const double width = box.re1 - box.re0, height = box.im1 - box.im0;
  const Box reach = enlarged(box);
  const int rows = std::max(1, static_cast<int>(std::ceil(height / spacing)));
  if (rows > 4096) return std::nullopt;  // a box far taller than its roots' spacing
  auto run = [&](Complex start) {
    const auto s = newton_within(f, start, reach, tolerance);
    if (!s || !box.contains(*s, 0.0)) return false;  // strictly inside: no edge meets a root
    for (Complex t : found)
      if (same_root(*s, t)) return false;
    found.push_back(*s);
    return true;
  };
  auto row_im = [&](int row) { return box.im0 + (row + 0.5) * height / rows; };
  // Up the chain: the next start extrapolates the last two roots (one row
  // further when that is not above the last root), else the next row.
  Complex start{box.centre().real(), row_im(0)};
  while (start.imag() < box.im1) {
    if (run(start)) {
      if (static_cast<int>(found.size()) == count) return found;
      const Complex last = found.back();
      const Complex next =
          found.size() >= 2 ? 2.0 * last - found[found.size() - 2] : last + Complex(0, 4 * spacing);
      start = next.imag() > last.imag() + 0.5 * spacing ? next : last + Complex(0, spacing);
    } else {
      start += Complex(0, spacing);
    }
  }
  for (int row = 0; row < rows; ++row)
    for (double column : {0.5, 0.25, 0.75, 0.0, 1.0}) {
      run({box.re0 + column * width, row_im(row)});
      if (static_cast<int>(found.size()) == count) return found;
    }
  return std::nullopt;
}

// Real roots exactly real, conjugate pairs exactly conjugate, duplicates merged.
std::vector<Complex> tidy(std::vector<Complex> roots) {
  for (auto& s : roots)
    if (std::abs(s.imag()) < 1e-10 * std::max(1.0, std::abs(s))) s = {s.real(), 0.0};
  std::vector<Complex> unique;
  for (const auto& s : roots) {
    bool seen = false;
    for (const auto& t : unique) seen = seen || same_root(s, t);
    if (!seen) unique.push_back(s);
  }
  for (auto& s : unique)
    if (s.imag() < 0)
      for (const auto& t : unique)
        if (t.imag() > 0 && same_root(s, std::conj(t))) s = std::conj(t);
  std::sort(unique.begin(), unique.end(), [](Complex x, Complex y) {
    if (x.real() != y.real()) return x.real() > y.real();
    return x.imag() > y.imag();
  });
  // s = 0 (up to the accuracy of D*) first.
  auto zero =
      std::find_if(unique.begin(), unique.end(), [](Complex s) { return std::abs(s) < 1e-8; });
  if (zero != unique.end()) std::rotate(unique.begin(), zero, zero + 1);
  return unique;
}

// The quadrature for F: e^{-s a} over a panel of width h is integrated to
// near machine precision (error about (w/2)^40/40! < 1e-16) by 20 Gauss nodes when w = |s| h / 2
// <= 11. The equilibrium's own nodes are used when they are no more than needed.
Characteristic characteristic(const Equilibrium& equilibrium, const SpectrumBox& options) {
  const QuadratureRule& rule = equilibrium.rule();
  const AgeModel& model = equilibrium.model();
  const double size =
      std::hypot(std::max(std::abs(options.re_min), std::abs(options.re_max)), options.im_max);
  const double needed = std::ceil(size * model.age_max / 22.0);
  if (!(needed <= 1e5))
    throw InputError("spectrum_box", format_number(size),
                     "a box of size " + format_number(size) + " on ages [0, " +
                         format_number(model.age_max) + "] needs " + format_number(needed) +
                         " quadrature panels (more than 1e5): the kernel lives on a much smaller "
                         "part of [0, A] than the age axis; lower age_max");
  const int panels = std::max(1, static_cast<int>(needed));
  QuadratureRule own = gauss_legendre_rule(0.0, model.age_max, panels, 20, breakpoints(model));
  if (own.nodes.size() >= rule.nodes.size() && rule.points >= 20)
    return Characteristic(rule, rule.weights.array() * equilibrium.kernel_at_nodes().array());
  Eigen::ArrayXd weights(own.nodes.size());
  for (Eigen::Index i = 0; i < own.nodes.size(); ++i)
    weights[i] = own.weights[i] * equilibrium.normalised_kernel(own.nodes[i]);
  return Characteristic(own, weights);
}

// The age below which all but 1e-9 of the density k~ lies (A if that is above A/2).
double kernel_extent(const Equilibrium& equilibrium) {
  const double age_max = equilibrium.model().age_max;
  const QuadratureRule& rule = equilibrium.rule();
  const Eigen::VectorXd& tail = equilibrium.kernel_tail_at_nodes();
  double extent = age_max;
  for (Eigen::Index i = tail.size() - 1; i >= 0 && tail[i] <= 1e-9; --i) extent = rule.nodes[i];
  return extent > 0.5 * age_max ? age_max : extent;
}

// A searchable box (InputError otherwise), checked before F's quadrature is chosen for it.
void check_box(const Equilibrium& equilibrium, const SpectrumBox& options) {
  if (!(options.re_min < options.re_max) || !(options.im_max > 0) ||
      !std::isfinite(options.re_min) || !std::isfinite(options.re_max) ||
      !std::isfinite(options.im_max))
    throw InputError("spectrum_box",
                     format_number(options.re_min) + "," + format_number(options.re_max) + "," +
                         format_number(options.im_max),
                     "needs RE_MIN < RE_MAX and IM_MAX > 0, all finite");
  if (-options.re_min * equilibrium.model().age_max > 600)
    throw InputError("spectrum_box", format_number(options.re_min),
                     "RE_MIN * A must be > -600 (e^{-s a} would overflow)");
}

// The roots in `options` (a checked box, or a part of one), with F's
// quadrature chosen for the whole box, so that a part finds the same roots.
Spectrum search(const Equilibrium& equilibrium, const Characteristic& f, const SpectrumBox& options,
                double tolerance, bool newton_first) {
  const double age_max = equilibrium.model().age_max;
  Sampler sampler(f, 2.5 / age_max);  // each term e^{-s a} turns by at most 2.5 rad per step
  Box box{options.re_min, options.re_max, -options.im_max, options.im_max};
  std::optional<std::pair<Region, Region>> regions;
  for (int attempt = 0; attempt < 8 && !regions; ++attempt) {
    const double delta = std::min(1e-3 * (1 + attempt), 0.25 * options.im_max);
    try {
      regions = symmetric_regions(box, delta, sampler);
    } catch (const NearRoot&) {  // an edge meets a root: move the box outwards a little
      const double nudge = 1e-6 * (1 << attempt) * (options.re_max - options.re_min);
      box.re0 -= nudge, box.re1 += nudge, box.im1 += nudge;
    }
  }
  if (!regions) throw NumericalError("spectrum: the box boundary keeps meeting roots");
  const auto& [upper, strip] = *regions;
  const int in_upper = upper.count(), in_strip = strip.count();
  const int counted = 2 * in_upper + in_strip;
  Finder finder(f, sampler, tolerance);
  const double spacing = 0.5 * std::numbers::pi / kernel_extent(equilibrium);
  auto solve = [&](const Region& region, int count) {
    if (auto roots =
            newton_first ? newton_sweep(f, region.box, count, spacing, tolerance) : std::nullopt)
      finder.roots().insert(finder.roots().end(), roots->begin(), roots->end());
    else
      finder.solve(region, count, 0);
  };
  solve(upper, in_upper);
  const std::size_t upper_found = finder.roots().size();
  for (std::size_t i = 0; i < upper_found; ++i)
    finder.roots().push_back(std::conj(finder.roots()[i]));
  solve(strip, in_strip);
  Spectrum spectrum;
  spectrum.roots = tidy(std::move(finder.roots()));
  spectrum.counted = counted;
  spectrum.complete = static_cast<int>(spectrum.roots.size()) == spectrum.counted;
  spectrum.box = options;
  return spectrum;
}

}  // namespace

std::complex<double> characteristic_integral(const Equilibrium& equilibrium,
                                             std::complex<double> s) {
  const QuadratureRule& rule = equilibrium.rule();
  return Characteristic(rule, rule.weights.array() * equilibrium.kernel_at_nodes().array())
             .value(s) +
         1.0;
}

SpectrumBox spectrum_box(const Equilibrium& equilibrium, const SpectrumOptions& options) {
  const double age_max = equilibrium.model().age_max;
  const double l = kernel_extent(equilibrium);
  return {options.re_min.value_or(std::max(-20.0 / l, -500.0 / age_max)),
          options.re_max.value_or(2.0 / l), options.im_max.value_or(80.0 / l)};
}

Spectrum compute_spectrum(const Equilibrium& equilibrium, const SpectrumOptions& options) {
  const SpectrumBox box = spectrum_box(equilibrium, options);
  check_box(equilibrium, box);
  return search(equilibrium, characteristic(equilibrium, box), box, options.tolerance,
                options.newton_first);
}

Spectrum rightmost_roots(const Equilibrium& equilibrium, const SpectrumOptions& options) {
  const SpectrumBox box = spectrum_box(equilibrium, options);
  check_box(equilibrium, box);
  const Characteristic f = characteristic(equilibrium, box);
  // Newton from 16 points above the real axis, Re s = -1/(2l) and -2/l, Im s
  // spaced by pi/(2l) (l: the age below which the kernel lives); the starts only
  // decide how much of the box is searched, never which roots are reported.
  const double l = kernel_extent(equilibrium);
  const Box reach = enlarged({box.re_min, box.re_max, -box.im_max, box.im_max});
  std::optional<Complex> rightmost;
  for (double re : {-0.5 / l, -2.0 / l})
    for (int k = 1; k <= 8; ++k) {
      const auto s =
          newton_within(f, {re, k * std::numbers::pi / (2 * l)}, reach, options.tolerance);
      if (!s || std::abs(*s) < 1e-8 || !(s->real() > box.re_min && s->real() < box.re_max) ||
          !(std::abs(s->imag()) < box.im_max))
        continue;
      if (!rightmost || s->real() > rightmost->real()) rightmost = s;
    }
  if (!rightmost) return search(equilibrium, f, box, options.tolerance, options.newton_first);
  SpectrumBox part = box;
  part.re_min = std::max(box.re_min, rightmost->real() - 0.1 * (box.re_max - rightmost->real()));
  Spectrum spectrum = search(equilibrium, f, part, options.tolerance, options.newton_first);
  spectrum.rightmost_only = part.re_min > box.re_min;
  return spectrum;
}

}  // namespace yieldtrack
