#include "marops/models/vessel/vessel_model.hpp"

#include <cmath>

#include "marops/core/math/constants.hpp"

// First-order wave loads (force RAO per wave component) and the mean wave drift.
namespace marops::models {

using math::pi;

// A restored run continues bit-identically: the component sets and the RAO coefficients are rebuilt at the saved
// targets and heading.
void VesselModel::on_restore() {
  environment_.rebuild_components();
  rebuild_wave_coefficients(coefficient_heading_);
}

void VesselModel::rebuild_wave_coefficients(double heading) {
  coefficient_generation_ = environment_.generation();
  coefficient_heading_ = heading;
  for (int s = 0; s < 2; ++s) {
    const auto& comps = environment_.components(s);
    double* c = coefficients_[s].data();
    for (std::size_t i = 0; i < comps.size(); ++i) {
      double* ci = c + coefficient_stride * i;
      rao_.interpolate(comps[i].omega, comps[i].direction + pi - heading, ci, ci + 12, ci + 24);
      // beta = direction + pi - psi: d/dpsi = -d/dbeta; the curvature is stored halved (the Taylor term's 1/2).
      for (int k = 0; k < 12; ++k) {
        ci[k] *= wave_force_scale_;
        ci[12 + k] *= -wave_force_scale_;
        ci[24 + k] *= 0.5 * wave_force_scale_;
      }
    }
  }
}

void VesselModel::refresh_wave_coefficients(double t_mid, double heading) {
  // Per component: the RAO at its frequency and its heading relative to the bow (propagation direction = coming-from
  // direction + pi) and its heading derivative, times the force scale; refreshed when the sets change or the heading
  // moved by > 0.002 rad (compute_waves carries them to the state's heading in between, to second order).
  const bool refresh = environment_.generation() != coefficient_generation_ ||
                       std::fabs(heading - coefficient_heading_) > 0.002;
  if (refresh) rebuild_wave_coefficients(heading);
  // The mean drift of the whole sea at the coefficient heading; it changes only with the sets, the heading and
  // during a wave ramp (and once more when a ramp has ended).
  const bool ramp = environment_.wave_ramp_active(t_mid);
  if (!refresh && !ramp && !drift_ramp_was_active_) return;
  drift_ramp_was_active_ = ramp;
  ocean::WaveBlend blends[ocean::max_wave_systems];
  const int blend_count = environment_.wave_blends(t_mid, blends);
  const double rg = hull_.water_density * hull_.gravity;
  const double length = hull_.waterplane_area / hull_.beam;
  const double depth = hull_.displaced_volume / hull_.waterplane_area;
  drift_body_[0] = drift_body_[1] = 0.0;
  drift_yaw_ = 0.0;
  const auto& origin = environment_.components(1);
  for (int k = 0; k < blend_count; ++k) {
    const ocean::WaveBlend& w = blends[k];
    // Per system: its target components (with the origin's amplitude folded in when coherent), then, when it
    // cross-fades, its origin components.
    for (int s = 0; s < (w.coherent ? 1 : 2); ++s) {
      const auto& comps = environment_.components(s);
      const std::size_t begin = s == 0 ? w.target_begin : w.origin_begin, end = s == 0 ? w.target_end : w.origin_end;
      for (std::size_t i = begin; i < end; ++i) {
        // Mean drift (docs/models/vessel.md): 1/2 rho g a^2 R(k) (B |cos beta| + L |sin beta|) along the propagation,
        // with the reflection coefficient R = 1 - exp(-2 k depth) (long waves pass, short waves reflect).
        double amplitude = (s == 0 ? w.w_target : w.w_origin) * comps[i].amplitude;
        if (w.coherent && w.w_origin != 0.0) amplitude += w.w_origin * origin[w.origin_begin + i - w.target_begin].amplitude;
        const double beta = comps[i].direction + pi - coefficient_heading_;
        if (!drift_table_.empty()) {
          // The database's mean drift per amplitude^2 (surge, sway, yaw).
          const double a2 = wave_drift_scale_ * amplitude * amplitude;
          drift_body_[0] += a2 * mean_drift_of(comps[i].omega, beta, 0);
          drift_body_[1] += a2 * mean_drift_of(comps[i].omega, beta, 1);
          drift_yaw_ += a2 * mean_drift_of(comps[i].omega, beta, 5);
          continue;
        }
        const double reflection = 1.0 - std::exp(-2.0 * comps[i].wavenumber * depth);
        const double cb = std::cos(beta), sb = std::sin(beta);
        const double magnitude = 0.5 * rg * amplitude * amplitude * reflection * (hull_.beam * std::fabs(cb) + length * std::fabs(sb));
        drift_body_[0] += wave_drift_scale_ * magnitude * cb;
        drift_body_[1] += wave_drift_scale_ * magnitude * sb;
      }
    }
  }
}

void VesselModel::anchor_wave_phases(double t, double t_end, const double* x) {
  // The phasors of both sets are anchored exactly at the point wave_anchor_ (declared state) and rotated from there
  // (ocean/wave_phasors.hpp). A new point (t, north, east) is taken when the rotation could pass a quarter radian by
  // t_end (about 8 macro steps of 0.01 s at 3 rad/s), so the series stays far inside its range; the choice depends
  // on the time, the state and the anchor point only, so a restored run anchors where the original run did.
  const std::uint64_t generation = environment_.generation();
  bool renew = !wave_anchor_set_;
  for (int s = 0; s < 2 && !renew; ++s) {
    const auto& p = phasors_[s];
    if (p.anchored_at(wave_anchor_[0], wave_anchor_[1], wave_anchor_[2], generation)) {
      renew = p.delta_bound(t_end, x[0], x[1]) > 0.25;
    }
  }
  if (renew) {
    wave_anchor_[0] = t;
    wave_anchor_[1] = x[0];
    wave_anchor_[2] = x[1];
    wave_anchor_set_ = true;
  }
  for (int s = 0; s < 2; ++s) {
    if (phasors_[s].anchored_at(wave_anchor_[0], wave_anchor_[1], wave_anchor_[2], generation)) continue;
    phasors_[s].anchor(environment_.components(s), wave_anchor_[0], wave_anchor_[1], wave_anchor_[2]);
    phasors_[s].set_generation(generation);
    wave_cos_[s].resize(phasors_[s].size());
    wave_sin_[s].resize(phasors_[s].size());
  }
}

void VesselModel::compute_waves(double t, const double* x, double* tau) const {
  for (int d = 0; d < 6; ++d) tau[d] = 0.0;
  tau[0] = drift_body_[0];
  tau[1] = drift_body_[1];
  tau[5] = drift_yaw_;
  ocean::WaveBlend blends[ocean::max_wave_systems];
  const int blend_count = environment_.wave_blends(t, blends);
  const double north = x[0], east = x[1];
  const double heading_offset = x[5] - coefficient_heading_;  // the coefficients' heading slope carries them here
  const auto& a = environment_.components(0);
  const auto& b = environment_.components(1);
  // cos and sin of every component's phase at (t, north, east), rotated from the anchor of this macro step.
  phasors_[0].evaluate(t, north, east, wave_cos_[0].data(), wave_sin_[0].data());
  bool origin_phases = false;
  for (int k = 0; k < blend_count; ++k) origin_phases = origin_phases || (blends[k].w_origin != 0.0 && !blends[k].coherent);
  if (origin_phases) phasors_[1].evaluate(t, north, east, wave_cos_[1].data(), wave_sin_[1].data());
  // Components [begin, end) of one set with weight w_main; blend (coherent ramp): plus w_blend times the amplitude of
  // the origin component at blend_begin + (i - begin).
  auto accumulate = [&](const std::vector<ocean::WaveComponent>& comps, std::size_t begin, std::size_t end, const double* coef,
                        const std::vector<ocean::WaveComponent>* blend, std::size_t blend_begin, double w_main, double w_blend,
                        int set) {
    const double* cs = wave_cos_[set].data();
    const double* sn = wave_sin_[set].data();
    double sum[6] = {0, 0, 0, 0, 0, 0}, slope[6] = {0, 0, 0, 0, 0, 0}, curvature[6] = {0, 0, 0, 0, 0, 0};
    for (std::size_t i = begin; i < end; ++i) {
      const auto& c = comps[i];
      const double amplitude = blend ? w_main * c.amplitude + w_blend * (*blend)[blend_begin + i - begin].amplitude : w_main * c.amplitude;
      const double ac = amplitude * cs[i], as = amplitude * sn[i];
      const double* f = coef + coefficient_stride * i;
      for (int d = 0; d < 6; ++d) {
        sum[d] += f[2 * d] * ac - f[2 * d + 1] * as;
        slope[d] += f[12 + 2 * d] * ac - f[12 + 2 * d + 1] * as;
        curvature[d] += f[24 + 2 * d] * ac - f[24 + 2 * d + 1] * as;
      }
    }
    for (int d = 0; d < 6; ++d) tau[d] += sum[d] + heading_offset * (slope[d] + heading_offset * curvature[d]);
  };
  for (int k = 0; k < blend_count; ++k) {
    const ocean::WaveBlend& w = blends[k];
    if (w.w_origin == 0.0) {
      accumulate(a, w.target_begin, w.target_end, coefficients_[0].data(), nullptr, 0, 1.0, 0.0, 0);
    } else if (w.coherent) {
      accumulate(a, w.target_begin, w.target_end, coefficients_[0].data(), &b, w.origin_begin, w.w_target, w.w_origin, 0);
    } else {
      accumulate(a, w.target_begin, w.target_end, coefficients_[0].data(), nullptr, 0, w.w_target, 0.0, 0);
      accumulate(b, w.origin_begin, w.origin_end, coefficients_[1].data(), nullptr, 0, w.w_origin, 0.0, 1);
    }
  }
}

}  // namespace marops::models
