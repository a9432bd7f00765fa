#include "contact/material_table.hpp"

#include <algorithm>
#include <cmath>

#include "contact/damping_restitution.hpp"
#include "contact/normal_jkr.hpp"

namespace clod {

double effective_youngs_modulus(const Material& a, const Material& b) {
  return 1.0 / ((1.0 - a.poisson * a.poisson) / a.youngs_modulus() +
                (1.0 - b.poisson * b.poisson) / b.youngs_modulus());
}

double effective_shear_modulus(const Material& a, const Material& b) {
  return 1.0 / (2.0 * (2.0 - a.poisson) * (1.0 + a.poisson) / a.youngs_modulus() +
                2.0 * (2.0 - b.poisson) * (1.0 + b.poisson) / b.youngs_modulus());
}

PairParams make_pair_params(const Material& a, const Material& b, const Interaction& in) {
  PairParams p;
  p.e_star = effective_youngs_modulus(a, b);
  p.g_star = effective_shear_modulus(a, b);
  p.beta = beta_from_restitution(in.restitution);
  p.friction = in.static_friction;
  p.rolling_friction = in.rolling_friction;
  p.rolling_damping = in.rolling_damping;
  p.surface_energy = in.surface_energy;
  p.rolling = in.rolling;
  p.cohesion = in.surface_energy > 0.0 ? in.cohesion : CohesionModel::kNone;
  const FrictionLoad own_source =
      in.cohesion == CohesionModel::kJkrHysteretic ? FrictionLoad::kLammps : FrictionLoad::kEdem;
  p.friction_load = in.friction_load.value_or(own_source);
  p.rolling_load = in.rolling_load.value_or(p.friction_load);
  p.gap_friction = in.gap_friction;
  p.rolling_stick = in.rolling_stick;
  p.tangential_damping_ratio = std::sqrt(4.0 * p.g_star / p.e_star);
  p.jkr_root_coef = std::sqrt(4.0 * M_PI * p.surface_energy / p.e_star);
  p.jkr_adhesion_coef = 4.0 * std::sqrt(M_PI * p.surface_energy * p.e_star);
  if (p.cohesion != CohesionModel::kNone) {
    // |delta_c|^3 = K^3 gamma^2 R* / E*^2
    const double k = kJkrCriticalGapFactor;
    p.jkr_range_coef = k * k * k * p.surface_energy * p.surface_energy / (p.e_star * p.e_star);
  }
  return p;
}

MaterialTable::MaterialTable(std::vector<Material> materials)
    : materials_(std::move(materials)),
      pairs_(materials_.size() * materials_.size()),
      defined_(materials_.size() * materials_.size(), false) {}

void MaterialTable::set_interaction(int a, int b, const Interaction& interaction) {
  const PairParams p = make_pair_params(material(a), material(b), interaction);
  pairs_[index(a, b)] = p;
  pairs_[index(b, a)] = p;
  defined_[index(a, b)] = true;
  defined_[index(b, a)] = true;
}

double MaterialTable::max_cohesive_gap(double r_eff) const {
  double gap = 0.0;
  for (std::size_t k = 0; k < pairs_.size(); ++k) {
    if (defined_[k]) gap = std::max(gap, std::cbrt(pairs_[k].jkr_range_coef * r_eff));
  }
  return gap;
}

}  // namespace clod
