#include <Eigen/Dense>
#include <cmath>

#include "marops/core/error.hpp"
#include "marops/core/math/constants.hpp"
#include "marops/models/seakeeping/hydro_database_io.hpp"
#include "marops/models/seakeeping/motion_rao.hpp"
#include "marops/models/seakeeping/radiation_fit.hpp"
#include "marops/models/seakeeping/reference_point.hpp"
#include "marops/models/vessel/vessel_model.hpp"

// The database mode of the vessel model (docs/models/vessel.md, "Cummins' equation"): the database moved to the CG,
// A(inf), the fluid-memory state-space models, the restoring matrix, the excitation as a force RAO table and the
// mean drift.
namespace marops::models {

namespace {
using math::pi;
}

seakeeping::Matrix6d VesselModel::rigid_body_mass() const {
  seakeeping::Matrix6d m = seakeeping::Matrix6d::Zero();
  for (int k = 0; k < 3; ++k) {
    m(k, k) = mass_kg_;
    m(3 + k, 3 + k) = mass_kg_ * radius_gyration_[k] * radius_gyration_[k];
  }
  return m;
}

seakeeping::Matrix6d VesselModel::viscous_damping(double omega, double roll_amplitude) const {
  seakeeping::Matrix6d b = seakeeping::Matrix6d::Zero();
  for (int d = 0; d < 6; ++d) b(d, d) = damping_linear_total_[d];
  // Equivalent linearisation of B44q |p| p for p = w phi_a sin(w t): the same energy per cycle.
  b(3, 3) += 8.0 / (3.0 * pi) * omega * roll_amplitude * quadratic_roll_total_;
  return b;
}

void VesselModel::load_hydro_database(const std::string& path) {
  seakeeping::HydroDatabase raw;
  try {
    raw = seakeeping::read_hydro_database(path);
  } catch (const Error& e) {
    fail_parameter("hydro_database", std::string("cannot be used: ") + e.what());
  }
  if (std::fabs(raw.water_density_kg_m3 - hull_.water_density) > 1e-9 * hull_.water_density ||
      std::fabs(raw.gravity_m_s2 - hull_.gravity) > 1e-9 * hull_.gravity) {
    fail_parameter("hydro_database", "was computed for another water density or gravity than the model's (" +
                                         std::to_string(raw.water_density_kg_m3) + " kg/m3, " +
                                         std::to_string(raw.gravity_m_s2) + " m/s2)");
  }
  // Cummins' equation and its fluid-memory fit are the zero-speed ones (docs/models/vessel.md, "Forward speed").
  if (raw.forward_speed_m_s != 0.0) {
    fail_parameter("hydro_database", "was computed for a forward speed of " +
                                         std::to_string(raw.forward_speed_m_s) +
                                         " m/s; the time-domain model takes a zero-speed database (forward_speed_m_s 0)");
  }
  seakeeping::HydroDatabase db = seakeeping::complete_headings_by_symmetry(
      seakeeping::move_reference_point(raw, Eigen::Vector3d(hull_.lcg_rel_ap, tcg_rel_cl_, hull_.vcg_rel_bl)));
  // Strip theory leaves surge out (zero row and column): the manoeuvring added mass fills such diagonal entries.
  for (int d = 0; d < 6; ++d) {
    bool zero = db.added_mass_infinite ? (*db.added_mass_infinite)(d, d) == 0.0 : true;
    for (const auto& a : db.added_mass) zero = zero && a(d, d) == 0.0;
    if (!zero) continue;
    if (db.added_mass_infinite) (*db.added_mass_infinite)(d, d) = added_mass_[d];
    if (db.added_mass_zero) (*db.added_mass_zero)(d, d) = added_mass_[d];
    for (auto& a : db.added_mass) a(d, d) = added_mass_[d];
  }
  seakeeping::RadiationFitOptions options;
  memory_model_ = seakeeping::fit_radiation_model(db, options);
  for (const auto& k : memory_model_.kernels) {
    if (!k.passive) {
      fail_parameter("hydro_database", std::string("fluid-memory fit of ") + seakeeping::dof_name(k.row) + "-" +
                                           seakeeping::dof_name(k.col) + " is not passive");
    }
  }
  memory_.clear();
  memory_state_count_ = 0;
  for (const auto& k : memory_model_.kernels) {
    MemoryKernel m;
    m.row = k.row;
    m.col = k.col;
    m.order = k.model.order();
    m.offset = 12 + memory_state_count_;
    for (int i = 0; i < m.order; ++i) {
      for (int j = 0; j < m.order; ++j) m.a.push_back(k.model.a(i, j));
      m.b.push_back(k.model.b(i));
      m.c.push_back(k.model.c(i));
    }
    memory_state_count_ += static_cast<std::size_t>(m.order);
    memory_.push_back(std::move(m));
  }
  const seakeeping::Matrix6d a_inf = memory_model_.added_mass_infinite;
  db.added_mass_infinite = a_inf;
  const seakeeping::Matrix6d total = rigid_body_mass() + a_inf;
  const seakeeping::Matrix6d inverse = total.ldlt().solve(seakeeping::Matrix6d::Identity());
  if (!inverse.allFinite()) fail_parameter("hydro_database", "gives a singular mass matrix M_RB + A(inf)");
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) {
      mass_inverse_[6 * i + j] = inverse(i, j);
      added_mass_infinite_[6 * i + j] = a_inf(i, j);
      restoring_matrix_[6 * i + j] = db.restoring(i, j);
    }
    restoring_[i] = db.restoring(i, i);
    mass_total_[static_cast<std::size_t>(i)] = total(i, i);
  }

  // Excitation and drift as tables over (omega, beta) about the CG.
  rao_.omegas = db.frequencies_rad_s;
  rao_.headings = db.headings_rad;
  rao_.resize(rao_.omegas.size(), rao_.headings.size());
  drift_table_ = ForceRaoTable{};
  if (!db.mean_drift.empty()) {
    drift_table_.omegas = rao_.omegas;
    drift_table_.headings = rao_.headings;
    drift_table_.resize(rao_.omegas.size(), rao_.headings.size());
  }
  for (std::size_t f = 0; f < db.frequency_count(); ++f) {
    for (std::size_t h = 0; h < db.heading_count(); ++h) {
      for (int d = 0; d < 6; ++d) {
        rao_.re(f, h, d) = db.excitation[db.at(h, f)][d].real();
        rao_.im(f, h, d) = db.excitation[db.at(h, f)][d].imag();
        if (!db.mean_drift.empty()) drift_table_.re(f, h, d) = db.mean_drift[db.at(h, f)][d];
      }
    }
  }
  database_ = std::move(db);
  use_database_ = true;
}

double VesselModel::mean_drift_of(double omega, double beta, int dof) const {
  double v[12];
  drift_table_.interpolate(omega, beta, v);
  return v[2 * dof];
}

void VesselModel::restoring_from_database(const double* x, double* restoring) const {
  // C eta about the calm-water equilibrium with eta = (0, 0, down, roll, pitch, 0): no restoring of the horizontal
  // position and heading.
  const double eta[3] = {x[2], x[3], x[4]};
  for (int i = 0; i < 6; ++i) {
    const double* c = restoring_matrix_ + 6 * i + 2;
    restoring[i] = c[0] * eta[0] + c[1] * eta[1] + c[2] * eta[2];
  }
}

void VesselModel::cummins_accelerations(const double* x, const double* nu_r, const double* rhs_without_memory,
                                        const double* current_rate, double* xdot) const {
  double rhs[6];
  for (int i = 0; i < 6; ++i) {
    // The current's acceleration: the fluid's inertia A(inf) nu_c_dot (horizontal current).
    const double* a = added_mass_infinite_ + 6 * i;
    rhs[i] = rhs_without_memory[i] + a[0] * current_rate[0] + a[1] * current_rate[1] + a[2] * current_rate[2];
  }
  // Fluid memory: x_k' = A x_k + B nu_r,j ; mu_i += C x_k.
  for (const auto& k : memory_) {
    const double* s = x + k.offset;
    double* sd = xdot + k.offset;
    const double input = nu_r[k.col];
    double mu = 0.0;
    for (int i = 0; i < k.order; ++i) {
      const double* row = k.a.data() + static_cast<std::size_t>(i * k.order);
      double v = k.b[static_cast<std::size_t>(i)] * input;
      for (int j = 0; j < k.order; ++j) v += row[j] * s[j];
      sd[i] = v;
      mu += k.c[static_cast<std::size_t>(i)] * s[i];
    }
    rhs[k.row] -= mu;
  }
  for (int i = 0; i < 6; ++i) {
    const double* m = mass_inverse_ + 6 * i;
    xdot[6 + i] = m[0] * rhs[0] + m[1] * rhs[1] + m[2] * rhs[2] + m[3] * rhs[3] + m[4] * rhs[4] + m[5] * rhs[5];
  }
}

}  // namespace marops::models
