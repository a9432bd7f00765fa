#pragma once
// Contact parameters of one material pair, precomputed once so the hot loop only reads them.
#include <cstdint>

namespace clod {

/// Rolling resistance sub-model.
enum class RollingModel : std::uint8_t {
  kNone,
  /// Constant directional torque on each particle's own angular velocity, arm = centre to contact
  /// point (EDEM's default, "type A" of Ai et al. 2011).
  kConstantTorqueEdem,
  /// Constant directional torque on the relative angular velocity, arm = R* (LIGGGHTS `cdt`).
  kConstantTorqueRelative,
  /// Elastic-plastic spring-dashpot ("type C" of Ai et al. 2011), recommended for static piles.
  kEpsd,
};

/// Cohesion sub-model.
enum class CohesionModel : std::uint8_t {
  kNone,
  /// EDEM's "Hertz-Mindlin with JKR": attraction whenever the gap is below delta_c, on approach as
  /// on separation (reference study Eq. 3-7).
  kJkr,
  /// Hysteretic JKR (LAMMPS `jkr`, EDEM "JKR V2"): a contact forms only on touching (overlap >= 0)
  /// and then holds until the gap exceeds delta_c.
  kJkrHysteretic,
};

/// The normal load that bounds Coulomb friction and the rolling torque of a cohesive contact.
enum class FrictionLoad : std::uint8_t {
  /// EDEM's Hertz-Mindlin with JKR: the positive, repulsive (Hertzian) part of the JKR force,
  /// L = 4 E* a^3 / (3 R*), with a the JKR contact radius; 12 pi gamma R* at zero net force, and
  /// still positive in the attractive range (a > 0 down to delta_c).
  kEdem,
  /// LAMMPS' granular `jkr`: the net elastic force plus twice the pull-off force,
  /// L = |F + 6 pi gamma R*|; 6 pi gamma R* at zero net force.
  kLammps,
  /// The net JKR normal force, L = |F_JKR| (elastic and adhesive, without damping): EDEM's
  /// rolling friction documentation writes its torque with "the normal force" F_n; about the
  /// weight a contact carries in a pile at rest, a few percent of the others there.
  kNet,
};

/// Everything the contact law needs about a material pair. SI units throughout. Derived:
/// make_pair_params sets every field from the materials and the Interaction, whose defaults are
/// the user's; the zeros here are only the state before it.
struct PairParams {
  double e_star = 0.0;    ///< effective Young's modulus E* (Pa)
  double g_star = 0.0;    ///< effective shear modulus G* (Pa)
  double beta = 0.0;      ///< damping ratio from restitution, ln e / sqrt(ln^2 e + pi^2) (<= 0)
  double friction = 0.0;  ///< static (sliding) friction coefficient mu_s
  double rolling_friction = 0.0;  ///< rolling friction coefficient mu_r
  double rolling_damping = 0.0;   ///< EPSD viscous damping ratio eta_r (Ai et al. 2011)
  double surface_energy = 0.0;    ///< JKR surface energy gamma (J/m^2)
  RollingModel rolling = RollingModel::kConstantTorqueEdem;
  CohesionModel cohesion = CohesionModel::kNone;
  FrictionLoad friction_load = FrictionLoad::kEdem;  ///< bounds sliding (cohesive pairs only)
  FrictionLoad rolling_load = FrictionLoad::kEdem;   ///< bounds the rolling torque (cohesive only)
  /// Friction and rolling resistance also in JKR's attractive range (delta < 0, a > 0), as the
  /// JKR contact radius has it; false: only while the spheres overlap (delta >= 0), the spring
  /// forgotten in the gap (another reading of EDEM's "same calculations as Hertz-Mindlin").
  bool gap_friction = true;
  /// The `edem` rolling torque as dry friction that can hold (ContactOutput::rolling_i/_j,
  /// applied by the integrator: it stops a spin, never reverses it). false (the default): as
  /// EDEM's documentation writes it, along the current spin, which chatters at rest.
  bool rolling_stick = false;
  /// Derived (set by make_pair_params): |delta_c|^3 / R* (m^2), so the hot loop tests the end of
  /// the cohesive range as -delta^3 > jkr_range_coef R* without a cube root.
  double jkr_range_coef = 0.0;
  /// Derived: sqrt(4 pi gamma / E*) (m^-1/2), so the JKR quartic's p = R* jkr_root_coef.
  double jkr_root_coef = 0.0;
  /// Derived: 4 sqrt(pi gamma E*) (N m^-3/2), the adhesive term of Eq. 3.
  double jkr_adhesion_coef = 0.0;
  /// Derived: sqrt(S_t / S_n) = sqrt(4 G* / E*), so tangential damping reuses the normal sqrt.
  double tangential_damping_ratio = 0.0;
};

}  // namespace clod
