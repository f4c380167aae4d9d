// The proven range of D* over an uncertainty box (see the header): age cells
// enclosed with the constants as intervals, bisection in D on each sub-box,
// branch and bound over sub-boxes for each end.
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <queue>
#include <set>

#include <yieldtrack/model/assumptions.h>
#include <yieldtrack/model/equilibrium.h>
#include <yieldtrack/model/equilibrium_enclosure.h>
#include <yieldtrack/model/errors.h>

namespace yieldtrack {

namespace {

using SubBox = std::vector<Interval>;  // one interval per constant of Setup::names

// What the enclosure of F needs, fixed for the whole search.
struct Setup {
  const AgeModel* model = nullptr;
  const Uncertainty* uncertainty = nullptr;
  std::vector<std::string> names;  // the box's constants that mu or k use
  SubBox whole;
  std::optional<AgeFunction> k1, k2, mu1, mu2;  // derivatives in a (all or none)
  int age_cells = 0;                            // uniform cells before the breakpoints
  std::vector<double> edges;                    // age cells
  // d mu / d theta_i and d k / d theta_i (for the mean-value form)
  std::vector<AgeFunction> mu_theta, k_theta;
  EquilibriumEnclosureOptions options;
};

ConstantIntervals constants_of(const Setup& s, const SubBox& box) {
  ConstantIntervals c;
  for (std::size_t i = 0; i < s.names.size(); ++i) c[s.names[i]] = box[i];
  return c;
}

// f on x for every value of the constants in c; entire() when unbounded.
Interval enclose_with(const AgeFunction& f, const Interval& x, const ConstantIntervals& c) {
  if (const Expression* tree = f.tree()) {
    const Interval e = tree->enclose(x, c);
    return e.bounded() ? e : Interval::entire();
  }
  if (std::optional<Interval> e = f.enclose(x.lo, x.hi); e && e->bounded()) return *e;
  return Interval::entire();
}

Interval point(double x) { return Interval::point(x); }

// The weights of the Taylor form at m on [a, b]: b - a, ((b-m)^2 - (m-a)^2)/2
// and ((b-m)^3 + (m-a)^3)/6 (the integral of (x-m)^2/2 over the cell).
struct TaylorWeights {
  Interval length, first, second;
};

TaylorWeights taylor_weights(double a, double m, double b) {
  const Interval right = point(b) - point(m), left = point(m) - point(a);
  return {right + left, (right * right - left * left) * point(0.5),
          (right * right * right + left * left * left) / point(6)};
}

Interval taylor_integral(const TaylorWeights& w, const Interval& f, const Interval& f1,
                         const Interval& f2) {
  return w.length * f + w.first * f1 + w.second * f2;
}

// One age cell [a, b] on one sub-box: everything that does not depend on D.
struct AgeCell {
  double a = 0, m = 0, b = 0;
  bool taylor = false;
  TaylorWeights weights;
  Interval k_m, k1_m, mu_m, M_m;               // at m
  Interval k_c, k1_c, k2_c, mu_c, mu1_c, M_c;  // on [a, b]
  std::vector<Interval> k_theta_c, M_theta_c;  // dk/dtheta_i, dM/dtheta_i on [a, b]
};

// int_from^to mu by the Taylor form at the middle; entire() when unbounded.
Interval mortality_integral(const Setup& s, double from, double to, const ConstantIntervals& c) {
  const double q = 0.5 * (from + to);
  const Interval x = {from, to};
  return taylor_integral(taylor_weights(from, q, to), enclose_with(s.model->mortality, point(q), c),
                         enclose_with(*s.mu1, point(q), c), enclose_with(*s.mu2, x, c));
}

// Fills the Taylor part of `cell`; false when some value is unbounded there.
bool fill_taylor(const Setup& s, const ConstantIntervals& c, const Interval& M_a, AgeCell& cell,
                 Interval& M_b) {
  if (!s.k1) return false;
  const Interval at_m = point(cell.m), on = {cell.a, cell.b};
  cell.weights = taylor_weights(cell.a, cell.m, cell.b);
  cell.k_m = enclose_with(s.model->birth_kernel, at_m, c);
  cell.k1_m = enclose_with(*s.k1, at_m, c);
  cell.mu_m = enclose_with(s.model->mortality, at_m, c);
  cell.k1_c = enclose_with(*s.k1, on, c);
  cell.k2_c = enclose_with(*s.k2, on, c);
  cell.mu1_c = enclose_with(*s.mu1, on, c);
  cell.M_m = M_a + mortality_integral(s, cell.a, cell.m, c);
  M_b = cell.M_m + mortality_integral(s, cell.m, cell.b, c);
  for (const Interval* v :
       {&cell.k_m, &cell.k1_m, &cell.mu_m, &cell.k1_c, &cell.k2_c, &cell.mu1_c, &cell.M_m, &M_b})
    if (!v->bounded()) return false;
  return true;
}

std::vector<AgeCell> cells_on(const Setup& s, const SubBox& box, bool with_derivatives) {
  const ConstantIntervals c = constants_of(s, box);
  std::vector<AgeCell> cells;
  Interval M_a = point(0);
  std::vector<Interval> M_theta_a(with_derivatives ? s.names.size() : 0, point(0));
  for (std::size_t i = 0; i + 1 < s.edges.size(); ++i) {
    AgeCell cell;
    cell.a = s.edges[i], cell.b = s.edges[i + 1], cell.m = 0.5 * (cell.a + cell.b);
    const Interval on = {cell.a, cell.b};
    cell.k_c = enclose_with(s.model->birth_kernel, on, c);
    cell.mu_c = enclose_with(s.model->mortality, on, c);
    Interval M_b;
    cell.taylor = fill_taylor(s, c, M_a, cell, M_b);
    if (!cell.taylor) M_b = M_a + (point(cell.b) - point(cell.a)) * cell.mu_c;
    // mu >= 0 (A1, proven first): M is nondecreasing, so M([a, b]) lies in [M(a), M(b)].
    cell.M_c = Interval{M_a.lo, M_b.hi, M_a.defined && M_b.defined};
    // dM/dtheta_i = int_0^a dmu/dtheta_i: its value at a plus [0, b - a] times its rate.
    for (std::size_t i = 0; i < M_theta_a.size(); ++i) {
      const Interval rate = (point(cell.b) - point(cell.a)) * enclose_with(s.mu_theta[i], on, c);
      cell.k_theta_c.push_back(enclose_with(s.k_theta[i], on, c));
      cell.M_theta_c.push_back(M_theta_a[i] + hull(point(0), rate));
      M_theta_a[i] = M_theta_a[i] + rate;
    }
    cells.push_back(cell);
    M_a = M_b;
  }
  return cells;
}

// F(D, box) from the cells (entire() when some value is unbounded), and
// with `slopes` the Riemann enclosures of dF/dtheta_i over the box,
//   dF/dtheta_i = int (dk/dtheta_i - k dM/dtheta_i) exp(-D a - M) da.
Interval lotka_sharpe_enclosure(const std::vector<AgeCell>& cells, double dilution,
                                std::vector<Interval>* slopes = nullptr) {
  const Interval D = point(dilution);
  Interval sum = point(0);
  for (const AgeCell& c : cells) {
    const Interval decay_c = exp(-(D * Interval{c.a, c.b} + c.M_c));
    const Interval h = point(c.b) - point(c.a);
    if (slopes)
      for (std::size_t i = 0; i < slopes->size(); ++i)
        (*slopes)[i] = (*slopes)[i] + h * (c.k_theta_c[i] - c.k_c * c.M_theta_c[i]) * decay_c;
    if (!c.taylor) {
      sum = sum + h * c.k_c * decay_c;
      continue;
    }
    const Interval decay_m = exp(-(D * point(c.m) + c.M_m));
    const Interval g1_m = D + c.mu_m, g1_c = D + c.mu_c;
    const Interval f_m = c.k_m * decay_m, f1_m = (c.k1_m - c.k_m * g1_m) * decay_m;
    const Interval f2_c =
        (c.k2_c - point(2) * c.k1_c * g1_c - c.k_c * c.mu1_c + c.k_c * g1_c * g1_c) * decay_c;
    sum = sum + taylor_integral(c.weights, f_m, f1_m, f2_c);
  }
  return sum.bounded() ? sum : Interval::entire();
}

// The cells of a sub-box: on the whole sub-box (with the slopes) and at its centre.
struct BoxCells {
  std::vector<AgeCell> whole, centre;
  SubBox offsets;  // B_i - centre_i
};

// F(D, B) as the intersection of the direct enclosure and the mean-value form
//   F(D, centre) + sum_i dF/dtheta_i(D, B) (B_i - centre_i).
Interval box_enclosure(const BoxCells& cells, double dilution) {
  std::vector<Interval> slopes(cells.offsets.size(), point(0));
  const Interval direct = lotka_sharpe_enclosure(cells.whole, dilution, &slopes);
  Interval centred = lotka_sharpe_enclosure(cells.centre, dilution);
  for (std::size_t i = 0; i < slopes.size(); ++i) centred = centred + slopes[i] * cells.offsets[i];
  if (!centred.bounded()) return direct;
  if (!direct.bounded()) return centred;
  return {std::max(direct.lo, centred.lo), std::min(direct.hi, centred.hi), true};
}

// F(D) < 1 proven (upper) or F(D) > 1 proven (lower): D is above / below every D* of the box.
bool proven_beyond(const BoxCells& cells, double dilution, bool upper) {
  const Interval f = box_enclosure(cells, dilution);
  if (!f.bounded()) return false;
  return upper ? f.hi < 1 : f.lo > 1;
}

// The proven bound of D* on a sub-box, searched outward from `start` (a
// sampled D* of the box) and refined by bisection; nullopt when it is not
// proven inside (D_min, D_max).
std::optional<double> box_bound(const Setup& s, const BoxCells& cells, double start, bool upper) {
  const double limit = upper ? s.model->dilution_max : s.model->dilution_min;
  const double sign = upper ? 1 : -1;
  double inner = start, step = 1e-4, outer = start;
  for (;;) {
    outer = upper ? std::min(start + step, limit) : std::max(start - step, limit);
    if (proven_beyond(cells, outer, upper)) break;
    if (outer == limit) return std::nullopt;
    inner = outer, step *= 4;
  }
  while (sign * (outer - inner) > s.options.dilution_tolerance) {
    const double mid = 0.5 * (inner + outer);
    (proven_beyond(cells, mid, upper) ? outer : inner) = mid;
  }
  return outer;
}

Constants values_at(const Setup& s, const std::vector<double>& x) {
  Constants values;
  for (std::size_t i = 0; i < s.names.size(); ++i) values[s.names[i]] = x[i];
  return values;
}

std::string end_name(const UncertainInterval& r, double v) {
  if (v == r.lo && v == r.hi) return "";
  if (v == r.lo) return " (its lower end)";
  if (v == r.hi) return " (its upper end)";
  return " (inside its interval)";
}

// InputError for the plant `values` of the box: "the plant at k0 = 2.1 (its
// upper end), ... <what>".
[[noreturn]] void refuse_plant(const Uncertainty& u, const Constants& values,
                               const std::string& what) {
  std::string plant, field = u.path + (u.source == "fit" ? ".fit" : ".constants");
  std::string value = box_text(u);
  bool named = false;
  for (const auto& [name, range] : u.constants) {
    const auto it = values.find(name);
    if (it == values.end()) continue;
    plant += (plant.empty() ? "" : ", ") + name + " = " + format_number(it->second) +
             end_name(range, it->second);
    if (!named && u.source != "fit" && (it->second == range.lo || it->second == range.hi))
      field += "." + name,
          named = true,
          value = "[" + format_number(range.lo) + ", " + format_number(range.hi) + "]";
  }
  throw InputError(field, value, "the plant at " + plant + " " + what);
}

// D* of one plant of the box, checked against B1.
double plant_dilution(const Setup& s, const Constants& values) {
  double d = 0;
  try {
    d = equilibrium_dilution(model_at(*s.model, values));
  } catch (const InputError& e) {
    refuse_plant(*s.uncertainty, values, "has no equilibrium: " + e.rule());
  }
  const double lo = s.model->dilution_min, hi = s.model->dilution_max;
  if (!(d > lo && d < hi))
    refuse_plant(
        *s.uncertainty, values,
        "has D* = " + format_number(d) +
            (d <= lo ? " <= D_min = " + format_number(lo) : " >= D_max = " + format_number(hi)) +
            " (B1 needs D* in (D_min, D_max) for every plant of the box); narrow the "
            "interval or widen the model's dilution_bounds");
  return d;
}

struct PlantDilution {
  double dilution = 0;
  Constants at;
};

struct Node {
  SubBox box;
  double bound = 0;
  bool proven = false;
  int split = -1;  // the constant to split next
};

std::vector<double> centre(const SubBox& box) {
  std::vector<double> x;
  for (const Interval& i : box) x.push_back(0.5 * (i.lo + i.hi));
  return x;
}

BoxCells box_cells(const Setup& s, const SubBox& box) {
  BoxCells cells;
  SubBox centre_box;
  for (const Interval& b : box) {
    const double c = 0.5 * (b.lo + b.hi);
    centre_box.push_back(point(c));
    cells.offsets.push_back(b - point(c));
  }
  cells.whole = cells_on(s, box, true);
  cells.centre = cells_on(s, centre_box, false);
  return cells;
}

// The constant to split: the largest share |dF/dtheta_i| (B_i - c_i) of the
// mean-value form's width at D (-1: no constant has width).
int split_dimension(const BoxCells& cells, const SubBox& box, double dilution) {
  std::vector<Interval> slopes(box.size(), point(0));
  lotka_sharpe_enclosure(cells.whole, dilution, &slopes);
  int best = -1;
  double largest = -1;
  for (std::size_t i = 0; i < box.size(); ++i) {
    if (!(box[i].hi > box[i].lo)) continue;
    const double share = slopes[i].bounded()
                             ? std::max(std::abs(slopes[i].lo), std::abs(slopes[i].hi))
                             : std::numeric_limits<double>::infinity();
    const double w = share * (box[i].hi - box[i].lo);
    if (w > largest) largest = w, best = static_cast<int>(i);
  }
  return best;
}

struct EndResult {
  double bound = 0;
  PlantDilution best;
  int boxes = 0;
  bool within = false;
};

class EndSearch {
 public:
  EndSearch(const Setup& s, bool upper, PlantDilution best) : s_(s), upper_(upper), best_(best) {}

  EndResult run() {
    push(s_.whole);
    const double tol = 0.5 * s_.options.tolerance;
    while (true) {
      const Node& top = queue_.top();
      if (top.proven && std::abs(top.bound - best_.dilution) <= tol) return result(true);
      const int dim = top.split;
      if (boxes_ >= s_.options.max_boxes || dim < 0) break;
      SubBox left = top.box, right = top.box;
      const double mid = 0.5 * (top.box[dim].lo + top.box[dim].hi);
      left[dim].hi = mid, right[dim].lo = mid;
      queue_.pop();
      push(left), push(right);
    }
    if (!queue_.top().proven)
      throw NumericalError(std::string("the D* enclosure over the box could not prove D* ") +
                           (upper_ ? "< D_max" : "> D_min") + " for every plant within " +
                           std::to_string(s_.options.max_boxes) +
                           " sub-boxes (max_boxes); narrow the box, or check the plants near " +
                           plant_text(*s_.uncertainty, values_at(s_, centre(queue_.top().box))));
    return result(false);
  }

 private:
  void push(const SubBox& box) {
    ++boxes_;
    const Constants at = values_at(s_, centre(box));
    const double d = plant_dilution(s_, at);
    if (upper_ ? d > best_.dilution : d < best_.dilution) best_ = {d, at};
    Node node{box, 0, false, -1};
    const BoxCells cells = box_cells(s_, box);
    if (std::optional<double> b = box_bound(s_, cells, d, upper_))
      node.bound = *b, node.proven = true;
    else
      node.bound = upper_ ? s_.model->dilution_max : s_.model->dilution_min;
    node.split = split_dimension(cells, box, node.bound);
    queue_.push(std::move(node));
  }

  EndResult result(bool within) const { return {queue_.top().bound, best_, boxes_, within}; }

  // The node with the outermost bound first; unproven nodes before proven ones.
  struct Outer {
    bool upper;
    bool operator()(const Node& x, const Node& y) const {
      if (x.proven != y.proven) return x.proven;
      return upper ? x.bound < y.bound : x.bound > y.bound;
    }
  };

  const Setup& s_;
  bool upper_;
  PlantDilution best_;
  int boxes_ = 0;
  std::priority_queue<Node, std::vector<Node>, Outer> queue_{Outer{upper_}};
};

std::vector<double> cell_edges(const AgeModel& model, int cells) {
  std::vector<double> edges;
  for (int i = 0; i <= cells; ++i) edges.push_back(model.age_max * i / cells);
  edges.back() = model.age_max;
  for (double b : breakpoints(model)) edges.push_back(b);
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  return edges;
}

// The derivatives of mu and k when both are smooth formulas (or constants).
void set_derivatives(Setup& s) {
  auto smooth = [](const AgeFunction& f) {
    return f.derivative() && (!f.tree() || f.tree()->nonsmooth_nodes().empty());
  };
  const AgeFunction &k = s.model->birth_kernel, &mu = s.model->mortality;
  if (!smooth(k) || !smooth(mu) || !smooth(*k.derivative()) || !smooth(*mu.derivative())) return;
  s.k1 = *k.derivative(), s.mu1 = *mu.derivative();
  s.k2 = *s.k1->derivative(), s.mu2 = *s.mu1->derivative();
}

// A1 over the box: mu, k, p >= 0 on every age cell for every constant value
// in the box (cells bisected where an enclosure dips below 0), and check_a1
// at every vertex (the signs and positive integrals of k and p).
void require_a1(const Setup& s, const ConstantIntervals& box) {
  for (const Constants& v : box_vertices(*s.uncertainty))
    if (AssumptionCheck a1 = check_a1(model_at(*s.model, v)); !a1.ok)
      refuse_plant(*s.uncertainty, v, "breaks A1: " + a1.message);
  const AgeModel& m = *s.model;
  const std::pair<const AgeFunction*, const char*> functions[] = {
      {&m.mortality, "mu"}, {&m.birth_kernel, "k"}, {&m.output_weight, "p"}};
  for (const auto& [f, name] : functions)
    for (std::size_t i = 0; i + 1 < s.edges.size(); ++i) {
      std::vector<std::pair<double, int>> stack = {{s.edges[i], 0}};
      const double width = s.edges[i + 1] - s.edges[i];
      while (!stack.empty()) {
        const auto [a, depth] = stack.back();
        stack.pop_back();
        const double h = width / (1 << depth), b = std::min(a + h, s.edges[i + 1]);
        if (enclose_with(*f, {a, b}, box).lo >= 0) continue;
        if (depth == 12)
          throw InputError(s.uncertainty->path, box_text(*s.uncertainty),
                           std::string("A1 is not proven for every plant of the box: ") + name +
                               " may be negative on a in [" + format_number(a) + ", " +
                               format_number(b) + "] (its interval enclosure over the box)");
        stack.push_back({a, depth + 1}), stack.push_back({a + 0.5 * h, depth + 1});
      }
    }
}

// df/dtheta for a formula (0 for a table or a constant: they have no constants).
AgeFunction derivative_in(const AgeFunction& f, const std::string& name) {
  if (const Expression* tree = f.tree()) return AgeFunction::expression(tree->derivative(name));
  return AgeFunction::constant(0);
}

Setup make_setup(const AgeModel& model, const Uncertainty& u,
                 const EquilibriumEnclosureOptions& options) {
  Setup s;
  s.model = &model, s.uncertainty = &u, s.options = options;
  std::set<std::string> used;
  for (const AgeFunction* f : {&model.mortality, &model.birth_kernel})
    if (const Expression* tree = f->tree())
      for (const std::string& name : tree->used_constants()) used.insert(name);
  for (const auto& [name, range] : u.constants)
    if (used.count(name)) s.names.push_back(name), s.whole.push_back({range.lo, range.hi});
  set_derivatives(s);
  for (const std::string& name : s.names) {
    s.mu_theta.push_back(derivative_in(model.mortality, name));
    s.k_theta.push_back(derivative_in(model.birth_kernel, name));
  }
  s.age_cells = options.age_cells;
  s.edges = cell_edges(model, s.age_cells);
  return s;
}

void validate_options(const EquilibriumEnclosureOptions& o) {
  if (!(o.tolerance > 0) || !std::isfinite(o.tolerance))
    throw InputError("tolerance", format_number(o.tolerance), "must be > 0");
  if (o.age_cells < 1 || o.age_cells > 100000)
    throw InputError("age_cells", std::to_string(o.age_cells), "must be in [1, 100000]");
  if (o.max_boxes < 1) throw InputError("max_boxes", std::to_string(o.max_boxes), "must be >= 1");
  if (!(o.dilution_tolerance > 0) || !std::isfinite(o.dilution_tolerance))
    throw InputError("dilution_tolerance", format_number(o.dilution_tolerance), "must be > 0");
}

// Doubles the age cells (at most 6 times) until the nominal plant's D* is
// enclosed within tolerance / 4: the quadrature's share of the width.
void refine_cells(Setup& s, const Constants& nominal, double dilution) {
  SubBox point_box;
  for (const std::string& name : s.names) point_box.push_back(point(nominal.at(name)));
  const double step = s.options.tolerance / 8;
  for (int round = 0; round < 6; ++round) {
    const BoxCells cells = box_cells(s, point_box);
    if (proven_beyond(cells, dilution + step, true) && proven_beyond(cells, dilution - step, false))
      return;
    s.age_cells *= 2;
    s.edges = cell_edges(*s.model, s.age_cells);
  }
}

}  // namespace

EquilibriumEnclosure enclose_equilibrium(const AgeModel& model, const Uncertainty& u,
                                         const EquilibriumEnclosureOptions& options) {
  validate_options(options);
  validate(u, model);
  Setup s = make_setup(model, u, options);
  require_a1(s, box_intervals(u));
  Constants nominal;
  for (const std::string& name : s.names) nominal[name] = model.constants.at(name);
  PlantDilution low{plant_dilution(s, nominal), nominal}, high = low;
  refine_cells(s, nominal, low.dilution);
  for (const Constants& v : box_vertices(u)) {
    const double d = plant_dilution(s, v);
    if (d < low.dilution) low = {d, v};
    if (d > high.dilution) high = {d, v};
  }
  const EndResult top = EndSearch(s, true, high).run();
  const EndResult bottom = EndSearch(s, false, low).run();
  EquilibriumEnclosure e;
  e.lo = bottom.bound, e.hi = top.bound;
  e.sampled_lo = bottom.best.dilution, e.sampled_hi = top.best.dilution;
  e.argmin = bottom.best.at, e.argmax = top.best.at;
  e.boxes = top.boxes + bottom.boxes;
  e.taylor = s.k1.has_value();
  e.age_cells = s.age_cells;
  e.within_tolerance = top.within && bottom.within;
  return e;
}

std::optional<Interval> enclose_equilibrium_on(const AgeModel& model, const Uncertainty& box,
                                               int age_cells) {
  EquilibriumEnclosureOptions options;
  options.age_cells = age_cells;
  validate_options(options);
  const Setup s = make_setup(model, box, options);
  const double centre_dilution = plant_dilution(s, box_centre(box));
  const BoxCells cells = box_cells(s, s.whole);
  const std::optional<double> hi = box_bound(s, cells, centre_dilution, true);
  const std::optional<double> lo = box_bound(s, cells, centre_dilution, false);
  if (!hi || !lo) return std::nullopt;
  return Interval{*lo, *hi, true};
}

}  // namespace yieldtrack
