#pragma once
// Materials and the per-pair contact parameters derived from them (EDEM conventions).
#include <optional>
#include <string>
#include <vector>

#include "contact/pair_params.hpp"

namespace clod {

struct Material {
  std::string name;
  double density = 0.0;        ///< kg/m^3
  double shear_modulus = 0.0;  ///< G (Pa)
  double poisson = 0.0;        ///< nu (-)
  double youngs_modulus() const { return 2.0 * shear_modulus * (1.0 + poisson); }
};

/// What the user states about a material pair. These are the defaults of a scene's
/// `interactions:` entry (io/scene_key_tables reads them from here), except restitution, which a
/// scene must give.
struct Interaction {
  double restitution = 0.5;       ///< coefficient of restitution e (-)
  double static_friction = 0.0;   ///< mu_s (-); frictionless unless given, as scenes always had
  double rolling_friction = 0.0;  ///< mu_r (-)
  double rolling_damping = 0.3;   ///< EPSD damping ratio (-)
  double surface_energy = 0.0;    ///< JKR gamma (J/m^2); 0 = no cohesion
  RollingModel rolling = RollingModel::kConstantTorqueEdem;
  CohesionModel cohesion = CohesionModel::kJkr;  ///< used only when surface_energy > 0
  /// Load bounding friction; unset = the cohesion model's own source (classic JKR: EDEM,
  /// hysteretic JKR: LAMMPS).
  std::optional<FrictionLoad> friction_load;
  /// Load bounding the rolling torque; unset = the friction load (EDEM does not document a
  /// separate rolling load).
  std::optional<FrictionLoad> rolling_load;
  bool gap_friction = true;    ///< friction and rolling resistance in the cohesive gap (delta < 0)
  bool rolling_stick = false;  ///< `edem` rolling torque that stops a spin but never reverses it

  bool operator==(const Interaction&) const = default;
};

/// Effective moduli of two materials:
///   1/E* = (1-nu1^2)/E1 + (1-nu2^2)/E2,   1/G* = 2(2-nu1)(1+nu1)/E1 + 2(2-nu2)(1+nu2)/E2.
double effective_youngs_modulus(const Material& a, const Material& b);
double effective_shear_modulus(const Material& a, const Material& b);

/// Precomputes the contact parameters of one pair.
PairParams make_pair_params(const Material& a, const Material& b, const Interaction& interaction);

/// Dense symmetric table of pair parameters indexed by material.
class MaterialTable {
 public:
  explicit MaterialTable(std::vector<Material> materials = {});
  void set_interaction(int a, int b, const Interaction& interaction);
  bool has_interaction(int a, int b) const { return defined_[index(a, b)]; }
  const PairParams& pair(int a, int b) const { return pairs_[index(a, b)]; }
  /// The parameters of material a with every material b, in order: pair(a, b) is row[b].
  const PairParams* pair_row(int a) const { return &pairs_[index(a, 0)]; }
  const Material& material(int m) const { return materials_[static_cast<std::size_t>(m)]; }
  int size() const { return static_cast<int>(materials_.size()); }
  const std::vector<Material>& materials() const { return materials_; }
  /// Largest JKR cohesive gap |delta_c| of any pair for contacts of effective radius <= r_eff.
  double max_cohesive_gap(double r_eff) const;

 private:
  std::size_t index(int a, int b) const {
    return static_cast<std::size_t>(a) * materials_.size() + static_cast<std::size_t>(b);
  }
  std::vector<Material> materials_;
  std::vector<PairParams> pairs_;
  std::vector<bool> defined_;
};

}  // namespace clod
