#include "sweep_design.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "marops/core/error.hpp"
#include "marops/core/math/distributions.hpp"

namespace marops::app {

namespace {

// Uniform in (0, 1) from the top 53 bits, the same on every platform; never 0 or 1, so every quantile is finite.
double uniform_open(std::mt19937_64& rng) { return (static_cast<double>(rng() >> 11) + 0.5) * 0x1.0p-53; }

// An integer in [0, n) without modulo bias (rejection of the incomplete last block).
std::uint64_t below(std::mt19937_64& rng, std::uint64_t n) {
  const std::uint64_t limit = std::mt19937_64::max() - std::mt19937_64::max() % n;
  std::uint64_t x = rng();
  while (x >= limit) x = rng();
  return x % n;
}

std::string number_text(double x, int digits) {
  std::ostringstream s;
  s << std::setprecision(digits) << x;
  return s.str();
}

}  // namespace

double distribution_quantile(const Distribution& d, double u) {
  using K = Distribution::Kind;
  switch (d.kind) {
    case K::uniform: return d.a + u * (d.b - d.a);
    case K::discrete: {
      double cumulative = 0;
      for (std::size_t k = 0; k + 1 < d.values.size(); ++k) {
        cumulative += d.weights[k];
        if (u < cumulative) return d.values[k];
      }
      return d.values.back();
    }
    case K::normal:
    case K::lognormal: {
      // Truncation maps u into [F(lower), F(upper)] of the untruncated standard normal.
      const auto z_of = [&](double x) { return d.kind == K::normal ? (x - d.a) / d.b : (std::log(x) - d.a) / d.b; };
      const double lo = d.lower ? (d.kind == K::lognormal && *d.lower <= 0 ? 0.0 : math::normal_cdf(z_of(*d.lower))) : 0.0;
      const double hi = d.upper ? math::normal_cdf(z_of(*d.upper)) : 1.0;
      double p = lo + u * (hi - lo);
      p = std::clamp(p, 0x1.0p-60, 1.0 - 0x1.0p-53);
      const double z = math::normal_quantile(p);
      double x = d.kind == K::normal ? d.a + d.b * z : std::exp(d.a + d.b * z);
      if (d.lower) x = std::max(x, *d.lower);
      if (d.upper) x = std::min(x, *d.upper);
      return x;
    }
  }
  return 0;
}

std::vector<std::vector<double>> draw_samples(const Sampling& sampling, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  const std::size_t n = sampling.samples, dims = sampling.variables.size();
  std::vector<std::vector<double>> u(n, std::vector<double>(dims));
  if (sampling.method == Sampling::Method::monte_carlo) {
    for (auto& row : u) {
      for (double& x : row) x = uniform_open(rng);
    }
  } else {
    // Latin hypercube: per variable a random permutation of the n strata, one uniform draw inside each.
    for (std::size_t d = 0; d < dims; ++d) {
      std::vector<std::size_t> stratum(n);
      for (std::size_t i = 0; i < n; ++i) stratum[i] = i;
      for (std::size_t i = n; i > 1; --i) std::swap(stratum[i - 1], stratum[below(rng, i)]);  // Fisher-Yates
      for (std::size_t i = 0; i < n; ++i) u[i][d] = (double(stratum[i]) + uniform_open(rng)) / double(n);
    }
  }
  std::vector<std::vector<double>> x(n, std::vector<double>(dims));
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t d = 0; d < dims; ++d) {
      x[i][d] = distribution_quantile(sampling.variables[d].distribution, u[i][d]);
      if (!std::isfinite(x[i][d] * sampling.variables[d].scale)) {
        throw_config("sampled variable '" + sampling.variables[d].name + "': a drawn value times the scale is not finite");
      }
    }
  }
  return x;
}

SweepDesign design_sweep(const Sweep& sweep) {
  SweepDesign design;
  if (sweep.sampling) design.samples = draw_samples(*sweep.sampling, sweep.seed);
  const auto append = [](Case& c, const std::string& name, const std::string& level) {
    c.label += (c.label.empty() ? "" : " ") + name + "=" + level;
    c.short_label += (c.short_label.empty() ? "" : "/") + level;
  };
  std::vector<Case> cases(1);
  for (std::size_t f = 0; f < sweep.factors.size(); ++f) {
    std::vector<Case> next;
    for (const auto& c : cases) {
      for (std::size_t l = 0; l < sweep.factors[f].levels.size(); ++l) {
        Case n = c;
        n.level_index.push_back(l);
        append(n, sweep.factors[f].name, sweep.factors[f].levels[l].first);
        next.push_back(n);
      }
    }
    cases = std::move(next);
  }
  if (sweep.sampling) {
    std::vector<Case> next;
    for (const auto& c : cases) {
      for (std::size_t i = 0; i < design.samples.size(); ++i) {
        Case n = c;
        n.sample = i;
        append(n, "sample", std::to_string(i));
        next.push_back(n);
      }
    }
    cases = std::move(next);
  }
  design.points = cases.size();
  if (!sweep.seeds.empty()) {
    std::vector<Case> next;
    for (std::size_t p = 0; p < cases.size(); ++p) {
      for (std::size_t k = 0; k < sweep.seeds.size(); ++k) {
        Case n = cases[p];
        n.seed_index = k;
        n.point = p;
        append(n, "seed", std::to_string(sweep.seeds[k]));
        next.push_back(n);
      }
    }
    cases = std::move(next);
  } else {
    for (std::size_t p = 0; p < cases.size(); ++p) cases[p].point = p;
  }
  design.cases = std::move(cases);
  return design;
}

ScenarioOverrides case_overrides(const Sweep& sweep, const SweepDesign& design, const Case& c) {
  ScenarioOverrides o;
  o.duration_s = sweep.duration_s;
  o.base_step_s = sweep.base_step_s;
  o.sets = sweep.fixed_sets;
  for (std::size_t f = 0; f < sweep.factors.size(); ++f) {
    const auto& factor = sweep.factors[f];
    const auto& values = factor.levels[c.level_index[f]].second;
    for (std::size_t k = 0; k < factor.variables.size(); ++k) {
      o.sets.emplace_back(factor.variables[k], number_text(values[k], 17), factor.origins[k]);
    }
  }
  if (sweep.sampling) {
    for (std::size_t d = 0; d < sweep.sampling->variables.size(); ++d) {
      const auto& v = sweep.sampling->variables[d];
      for (std::size_t k = 0; k < v.variables.size(); ++k) {
        o.sets.emplace_back(v.variables[k], number_text(design.samples[c.sample][d] * v.scale, 17), v.origins[k]);
      }
    }
  }
  if (!sweep.seeds.empty()) o.seed = sweep.seeds[c.seed_index];
  return o;
}

}  // namespace marops::app
