#pragma once
// Critical time step estimates.
namespace clod {

/// Rayleigh wave time of the smallest particle (s):
///   T_R = pi R sqrt(rho / G) / (0.1631 nu + 0.8766)
/// Li, Xu & Thornton (2005), Powder Technol. 160, 219; EDEM's time-step guide.
double rayleigh_time(double radius, double density, double shear_modulus, double poisson);

/// Hertz contact duration of a head-on impact at relative normal speed v (s):
///   t_c = 2.9432 (15 m* / (16 E* sqrt(R*)))^(2/5) v^(-1/5)
/// Johnson, Contact Mechanics (1985), Section 11.4.
double hertz_contact_time(double m_eff, double r_eff, double e_star, double speed);

/// Default fraction of the Rayleigh time, and the largest one accepted without an explicit opt-out.
inline constexpr double kDefaultRayleighFraction = 0.2;
inline constexpr double kMaxRayleighFraction = 0.4;

}  // namespace clod
