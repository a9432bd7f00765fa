#pragma once
// The contact law: sub-models composed in a fixed order, LAMMPS-style,
//   normal (Hertz or JKR) -> normal damping -> normal load -> tangential (Mindlin) -> rolling
// for one particle-particle or particle-wall contact. Stateless apart from the contact's own
// history slice; no I/O, no allocation, no virtual calls: a CUDA backend can share it.
#include "contact/contact_history.hpp"
#include "contact/damping_restitution.hpp"
#include "contact/normal_hertz.hpp"
#include "contact/normal_jkr.hpp"
#include "contact/pair_params.hpp"
#include "contact/rolling_cdt.hpp"
#include "contact/rolling_epsd.hpp"
#include "contact/tangential_mindlin.hpp"

namespace clod {

/// Geometry and kinematics of one contact, seen from particle i. A wall is particle j with
/// R = infinity, m = infinity: r_eff = R_i, m_eff = m_i, arm_j = 0.
struct ContactInput {
  Vec3 normal;            ///< unit normal from j to i
  double overlap = 0.0;   ///< R_i + R_j - distance (m); negative when apart
  double r_eff = 0.0;     ///< R* (m)
  double m_eff = 0.0;     ///< m* (kg)
  double arm_i = 0.0;     ///< distance from i's centre to the contact point (m)
  double arm_j = 0.0;     ///< distance from j's centre to the contact point (m)
  Vec3 v_rel;             ///< velocity of i's surface relative to j's at the contact point (m/s)
  Vec3 omega_i, omega_j;  ///< angular velocities (rad/s)
  double rolling_inertia = 0.0;  ///< I_r of the EPSD model (kg m^2)
};

/// What one contact does to its two bodies.
struct ContactOutput {
  Vec3 force;     ///< on i (j gets -force)
  Vec3 torque_i;  ///< on i
  Vec3 torque_j;  ///< on j
  /// Magnitudes (N m) of the `edem` rolling torques with `rolling_stick`, not in torque_i/_j:
  /// the integrator applies their sum over a particle's contacts against its own spin, as dry
  /// friction (spin_kick_with_dry_rolling), because only the sum can tell a spin to stop.
  double rolling_i = 0.0, rolling_j = 0.0;
  bool active = false;
};

/// True while the pair is inside the range where the law acts (contact, or JKR cohesive gap).
CLOD_HD bool contact_in_range(const PairParams& p, double overlap, double r_eff,
                              const ContactHistory& history) {
  if (overlap >= 0.0) return true;
  if (p.cohesion == CohesionModel::kNone) return false;
  if (p.cohesion == CohesionModel::kJkrHysteretic && history.bonded == 0.0) return false;
  return -overlap * overlap * overlap <= p.jkr_range_coef * r_eff;
}

CLOD_HD_INLINE ContactOutput evaluate_contact(const PairParams& p, const ContactInput& c,
                                              ContactHistory& history, double dt) {
  ContactOutput out;
  if (!contact_in_range(p, c.overlap, c.r_eff, history)) {
    history = ContactHistory{};
    return out;
  }
  out.active = true;
  history.bonded = 1.0;  // marks a live contact; hysteretic JKR keeps it until delta_c
  const Vec3& n = c.normal;

  // 1. Normal elastic force; `repulsive` is its Hertzian part 4 E* a^3 / (3 R*).
  double contact_radius, elastic, repulsive;
  if (p.cohesion == CohesionModel::kNone) {
    contact_radius = hertz_contact_radius(c.r_eff, c.overlap);
    elastic = repulsive = hertz_force(p.e_star, c.r_eff, contact_radius);
  } else {
    // Eq. 3 through s = sqrt(a): F = 4 E* a^3 / (3 R*) - 4 sqrt(pi gamma E*) s^3.
    const double jp = c.r_eff * p.jkr_root_coef, jq = c.r_eff * c.overlap;
    double s =
        history.jkr_root > 0.0 ? jkr_refine_sqrt_contact_radius(history.jkr_root, jp, jq) : -1.0;
    if (s < 0.0) s = jkr_sqrt_contact_radius(jp, jq);
    history.jkr_root = s;
    contact_radius = s * s;
    // 4 E* a^3 / (3 R*) without dividing: on the root, a^2 / R* = delta + sqrt(4 pi gamma / E*) s
    // (Eq. 4).
    repulsive = (4.0 / 3.0) * p.e_star * contact_radius * (c.overlap + p.jkr_root_coef * s);
    elastic = repulsive - p.jkr_adhesion_coef * s * s * s;
  }

  // 2. Normal damping (may make the total slightly attractive at the end of an impact, on purpose).
  const double s_n = normal_stiffness(p.e_star, contact_radius);
  const double v_n = dot(c.v_rel, n);
  const double eta_n = damping_coefficient(p.beta, s_n, c.m_eff);
  const double normal_force = elastic - eta_n * v_n;

  // 3. The normal loads that bound friction and rolling. Without cohesion: the elastic force.
  //    The damping force integrates to zero over an impact (its coefficient depends on the
  //    overlap only), so the elastic impulse is the whole normal impulse and a sliding impact
  //    transfers mu times it, as impulse theory has it; nor does friction act while damping makes
  //    the force attractive. With JKR (docs/contact-law.md, "Friction load"): EDEM's positive
  //    repulsive part 4 E* a^3 / (3 R*), which stays positive in the attractive range because a
  //    does, or LAMMPS' |F + 6 pi gamma R*|.
  double friction_load = elastic, rolling_load = elastic;
  if (p.cohesion != CohesionModel::kNone) {
    const double lammps = std::fabs(elastic + 6.0 * M_PI * p.surface_energy * c.r_eff);
    const auto load = [&](FrictionLoad kind) {
      return kind == FrictionLoad::kEdem
                 ? repulsive
                 : (kind == FrictionLoad::kLammps ? lammps : std::fabs(elastic));
    };
    friction_load = load(p.friction_load);
    rolling_load = load(p.rolling_load);
  }

  // Without gap friction a contact in JKR's attractive range has only its normal force.
  if (!p.gap_friction && c.overlap < 0.0) {
    history.tangential = Vec3{};
    history.rolling = Vec3{};
    out.force = normal_force * n;
    return out;
  }

  // 4. Tangential spring, damping and Coulomb limit.
  const Vec3 v_t = c.v_rel - v_n * n;
  history.tangential = rotate_into_tangent_plane(history.tangential, n);
  const double s_t = tangential_stiffness(p.g_star, contact_radius);
  // eta_t = -2 sqrt(5/6) beta sqrt(S_t m*) = eta_n sqrt(S_t / S_n)
  const Vec3 tangential =
      mindlin_tangential_force(history.tangential, v_t, dt, s_t, eta_n * p.tangential_damping_ratio,
                               p.friction * friction_load);
  out.force = normal_force * n + tangential;
  const Vec3 n_cross_t = cross(n, tangential);
  out.torque_i = -c.arm_i * n_cross_t;
  out.torque_j = -c.arm_j * n_cross_t;

  // 5. Rolling resistance.
  if (p.rolling_friction > 0.0) {
    switch (p.rolling) {
      case RollingModel::kNone:
        break;
      case RollingModel::kConstantTorqueEdem:
        if (p.rolling_stick) {
          out.rolling_i = p.rolling_friction * rolling_load * c.arm_i;
          out.rolling_j = p.rolling_friction * rolling_load * c.arm_j;
          break;
        }
        out.torque_i += constant_rolling_torque_about(normalized_or_zero(c.omega_i),
                                                      p.rolling_friction, rolling_load, c.arm_i);
        out.torque_j += constant_rolling_torque_about(normalized_or_zero(c.omega_j),
                                                      p.rolling_friction, rolling_load, c.arm_j);
        break;
      case RollingModel::kConstantTorqueRelative: {
        const Vec3 torque = constant_rolling_torque(c.omega_i - c.omega_j, p.rolling_friction,
                                                    rolling_load, c.r_eff);
        out.torque_i += torque;
        out.torque_j -= torque;
        break;
      }
      case RollingModel::kEpsd: {
        const Vec3 omega_rel = c.omega_i - c.omega_j;
        const Vec3 omega_roll = omega_rel - dot(omega_rel, n) * n;
        history.rolling = rotate_into_tangent_plane(history.rolling, n);
        const double arm = p.rolling_friction * c.r_eff;
        const Vec3 torque =
            epsd_rolling_torque(history.rolling, omega_roll, dt, 2.25 * s_n * arm * arm,
                                p.rolling_damping, c.rolling_inertia, arm * rolling_load);
        out.torque_i += torque;
        out.torque_j -= torque;
        break;
      }
    }
  }
  return out;
}

}  // namespace clod
