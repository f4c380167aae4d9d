// Case values of grid, Monte Carlo and Latin hypercube designs.
#include <algorithm>
#include <boost/math/distributions/normal.hpp>
#include <cmath>
#include <numeric>

#include <yieldtrack/study/design.h>

namespace yieldtrack::study {

namespace {

std::uint64_t splitmix(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

// Inverse CDF of the parameter's distribution at u in (0, 1).
double draw(const Parameter& p, double u) {
  switch (p.kind) {
    case Parameter::Kind::kUniform:
      return p.first + (p.second - p.first) * u;
    case Parameter::Kind::kNormal:
      return p.first + p.second * boost::math::quantile(boost::math::normal(), u);
    case Parameter::Kind::kLognormal:
      return std::exp(p.first + p.second * boost::math::quantile(boost::math::normal(), u));
    default:
      return p.first;
  }
}

Json value_at(const Parameter& p, double u) {
  if (p.is_distribution()) return Json(draw(p, u));
  const auto n = static_cast<double>(p.values.size());
  return p.values[static_cast<std::size_t>(std::min(n - 1, std::floor(u * n)))];
}

}  // namespace

double counter_uniform(std::uint64_t seed, std::uint64_t case_index, std::uint64_t parameter,
                       std::uint64_t draw_index) {
  std::uint64_t h = splitmix(seed);
  h = splitmix(h ^ case_index);
  h = splitmix(h ^ (parameter << 32 | draw_index));
  return (static_cast<double>(h >> 11) + 0.5) * 0x1.0p-53;
}

std::vector<std::vector<long>> latin_strata(const SweepSpec& spec) {
  std::vector<std::vector<long>> strata;
  if (spec.design != Design::kLatinHypercube) return strata;
  for (std::size_t j = 0; j < spec.vary.size(); ++j) {
    std::vector<long> perm(static_cast<std::size_t>(spec.samples));
    std::iota(perm.begin(), perm.end(), 0L);
    // Fisher-Yates with the counter generator keyed by (seed, parameter): no shared stream.
    for (std::size_t i = perm.size(); i > 1; --i) {
      const double u = counter_uniform(spec.seed, i, j, 1);
      std::swap(perm[i - 1], perm[static_cast<std::size_t>(u * static_cast<double>(i))]);
    }
    strata.push_back(std::move(perm));
  }
  return strata;
}

std::vector<Json> case_values(const SweepSpec& spec, long index,
                              const std::vector<std::vector<long>>& strata) {
  std::vector<Json> values;
  if (spec.design == Design::kGrid) {
    long rest = index;
    values.resize(spec.vary.size());
    for (std::size_t j = spec.vary.size(); j-- > 0;) {
      const auto n = static_cast<long>(spec.vary[j].values.size());
      values[j] = spec.vary[j].values[static_cast<std::size_t>(rest % n)];
      rest /= n;
    }
    return values;
  }
  const auto i = static_cast<std::uint64_t>(index);
  for (std::size_t j = 0; j < spec.vary.size(); ++j) {
    double u = counter_uniform(spec.seed, i, j);
    if (spec.design == Design::kLatinHypercube)
      u = (static_cast<double>(strata[j][static_cast<std::size_t>(index)]) + u) /
          static_cast<double>(spec.samples);
    values.push_back(value_at(spec.vary[j], u));
  }
  return values;
}

}  // namespace yieldtrack::study
