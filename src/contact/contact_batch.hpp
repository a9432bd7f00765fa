#pragma once
// The contact law for a batch of particle-particle contacts, one lane per contact, in a form the
// compiler runs in vector registers (`omp simd`: 8 lanes per AVX-512 instruction, 4 with AVX2).
//
// It covers the soil model (classic JKR, with EDEM's rolling torque or none) and does, lane by
// lane, exactly the arithmetic of evaluate_contact in the same order: the pair loop gets the same
// results as from the scalar law, only several at once. Where the scalar law branches, every lane
// computes both sides and keeps one (the side it does not keep may hold a NaN, which is dropped).
// Two cases are left to the scalar law, marked kScalar: a contact without a previous JKR root (it
// takes the closed form, with a cube root and an arccosine) and a root that two Halley steps do
// not settle (the scalar law takes up to three). Both are rare once contacts persist.
//
// Plain data: one array of doubles, field after field (ContactBatchField), each `capacity` long,
// so a lane's fields are in separate arrays and a vector load takes consecutive lanes.
#include <cstddef>
#include <cstdint>

#include "contact/contact_law.hpp"

namespace clod {

/// Whether the batched law covers this pair's models.
CLOD_HD bool batch_law_covers(const PairParams& p) {
  return p.cohesion == CohesionModel::kJkr &&
         (p.rolling_friction == 0.0 || p.rolling == RollingModel::kNone ||
          p.rolling == RollingModel::kConstantTorqueEdem);
}

/// What the batched law made of a lane.
enum BatchLaneState : std::uint8_t {
  kBatchIdle = 0,    ///< out of range: the contact's history is emptied, no force
  kBatchActs = 1,    ///< acts: the outputs and the new history are in the batch
  kBatchScalar = 2,  ///< left to the scalar law (see above); nothing written
};

/// The batch's fields: the inputs, then the outputs (grouped by line, hence unformatted).
// clang-format off
enum ContactBatchField : std::size_t {
  // In: the separation d = x_i - x_j (minimum image) and |d|^2; radii and masses.
  kBatchDx, kBatchDy, kBatchDz, kBatchDist2, kBatchRi, kBatchRj, kBatchMi, kBatchMj,
  // In: v_i - v_j; omega_i, omega_j.
  kBatchDvx, kBatchDvy, kBatchDvz, kBatchWix, kBatchWiy, kBatchWiz, kBatchWjx, kBatchWjy,
  kBatchWjz,
  // In: the contact's history (tangential spring, JKR root).
  kBatchXix, kBatchXiy, kBatchXiz, kBatchRoot,
  // Out: force on i, torques on i and j, dry rolling resistances; the new history.
  kBatchFx, kBatchFy, kBatchFz, kBatchTix, kBatchTiy, kBatchTiz, kBatchTjx, kBatchTjy, kBatchTjz,
  kBatchRollingI, kBatchRollingJ, kBatchNewXix, kBatchNewXiy, kBatchNewXiz, kBatchNewRoot,
  kBatchFieldCount
};
// clang-format on

/// a where c holds, else b, component by component (a Vec3-valued ?: is copied through memory,
/// which keeps the loop scalar).
CLOD_HD Vec3 pick(bool c, const Vec3& a, const Vec3& b) {
  return {c ? a.x : b.x, c ? a.y : b.y, c ? a.z : b.z};
}

/// The law over lanes [0, lanes) of a batch whose fields are `capacity` long, all with the pair
/// parameters p (batch_law_covers(p)). Writes each lane's state and, for kBatchActs, its outputs.
inline void evaluate_contact_batch(const PairParams& params, double* data, std::uint8_t* state,
                                   std::size_t capacity, std::size_t lanes, double dt) {
  const auto in = [&](ContactBatchField f) -> const double* { return data + f * capacity; };
  const auto out = [&](ContactBatchField f) -> double* { return data + f * capacity; };
  const double* __restrict dx = in(kBatchDx);
  const double* __restrict dy = in(kBatchDy);
  const double* __restrict dz = in(kBatchDz);
  const double* __restrict dist2 = in(kBatchDist2);
  const double* __restrict ri = in(kBatchRi);
  const double* __restrict rj = in(kBatchRj);
  const double* __restrict mi = in(kBatchMi);
  const double* __restrict mj = in(kBatchMj);
  const double* __restrict dvx = in(kBatchDvx);
  const double* __restrict dvy = in(kBatchDvy);
  const double* __restrict dvz = in(kBatchDvz);
  const double* __restrict wix = in(kBatchWix);
  const double* __restrict wiy = in(kBatchWiy);
  const double* __restrict wiz = in(kBatchWiz);
  const double* __restrict wjx = in(kBatchWjx);
  const double* __restrict wjy = in(kBatchWjy);
  const double* __restrict wjz = in(kBatchWjz);
  const double* __restrict xix = in(kBatchXix);
  const double* __restrict xiy = in(kBatchXiy);
  const double* __restrict xiz = in(kBatchXiz);
  const double* __restrict root = in(kBatchRoot);
  double* __restrict fx = out(kBatchFx);
  double* __restrict fy = out(kBatchFy);
  double* __restrict fz = out(kBatchFz);
  double* __restrict tix = out(kBatchTix);
  double* __restrict tiy = out(kBatchTiy);
  double* __restrict tiz = out(kBatchTiz);
  double* __restrict tjx = out(kBatchTjx);
  double* __restrict tjy = out(kBatchTjy);
  double* __restrict tjz = out(kBatchTjz);
  double* __restrict rolling_i = out(kBatchRollingI);
  double* __restrict rolling_j = out(kBatchRollingJ);
  double* __restrict new_xix = out(kBatchNewXix);
  double* __restrict new_xiy = out(kBatchNewXiy);
  double* __restrict new_xiz = out(kBatchNewXiz);
  double* __restrict new_root = out(kBatchNewRoot);
  std::uint8_t* __restrict lane_state = state;

  // A copy: the outputs are doubles too, and through a reference the compiler would have to
  // load the parameters again after every store.
  const PairParams p = params;
  // Uniform over the batch: the compiler keeps them out of the lanes.
  const bool edem_friction = p.friction_load == FrictionLoad::kEdem;
  const bool lammps_friction = p.friction_load == FrictionLoad::kLammps;
  const bool edem_rolling_load = p.rolling_load == FrictionLoad::kEdem;
  const bool lammps_rolling_load = p.rolling_load == FrictionLoad::kLammps;
  const bool rolling = p.rolling_friction > 0.0 && p.rolling == RollingModel::kConstantTorqueEdem;
  const bool stick = p.rolling_stick;
  // Flags that combine with a lane's own conditions are compared in the lanes, as doubles: GCC 12
  // does not vectorise a select whose mask mixes a loaded bool with a comparison.
  const double gap_friction = p.gap_friction ? 1.0 : 0.0;
  const double dry_rolling_model = rolling && stick ? 1.0 : 0.0;
  const double explicit_rolling_model = rolling && !stick ? 1.0 : 0.0;
  const double edem_friction_load = edem_friction ? 1.0 : 0.0;
  const double lammps_friction_load = lammps_friction ? 1.0 : 0.0;
  const double edem_rolling_load_d = edem_rolling_load ? 1.0 : 0.0;
  const double lammps_rolling_load_d = lammps_rolling_load ? 1.0 : 0.0;
  const double jkr_root_coef = p.jkr_root_coef;
  const double pull_off = 6.0 * M_PI * p.surface_energy;

#pragma omp simd
  for (std::size_t l = 0; l < lanes; ++l) {
    // Geometry and kinematics, as the pair loop builds ContactInput.
    const double dist = std::sqrt(dist2[l]);
    const double touch = ri[l] + rj[l];
    const double overlap = touch - dist;
    const Vec3 n = Vec3{dx[l], dy[l], dz[l]} * (1.0 / dist);
    const double r_eff = ri[l] * rj[l] / touch;
    const double m_eff = mi[l] * mj[l] / (mi[l] + mj[l]);
    const double arm_i = ri[l] - 0.5 * overlap;
    const double arm_j = rj[l] - 0.5 * overlap;
    const Vec3 omega_i{wix[l], wiy[l], wiz[l]}, omega_j{wjx[l], wjy[l], wjz[l]};
    const Vec3 v_rel = Vec3{dvx[l], dvy[l], dvz[l]} - cross(arm_i * omega_i + arm_j * omega_j, n);
    const bool in_range =
        (overlap >= 0.0) | (-overlap * overlap * overlap <= p.jkr_range_coef * r_eff);

    // 1. JKR: up to two Halley steps from the previous root, as jkr_refine_sqrt_contact_radius
    //    takes them (a contact that moves takes two; the scalar law's third is left to it).
    //    Bitwise & and |, not && and ||, here and below: no branches in the lanes.
    const double jp = r_eff * jkr_root_coef, jq = r_eff * overlap;
    const JkrHalleyStep first = jkr_halley_step(root[l], jp, jq);
    const JkrHalleyStep second = jkr_halley_step(first.root, jp, jq);
    const bool valid = (root[l] > 0.0) & first.valid;
    const bool settled0 = valid & first.settled;
    const bool settled = settled0 | (valid & second.valid & second.settled);
    const double s = settled0 ? first.root : second.root;
    const double contact_radius = s * s;
    const double repulsive =
        (4.0 / 3.0) * p.e_star * contact_radius * (overlap + jkr_root_coef * s);
    const double elastic = repulsive - p.jkr_adhesion_coef * s * s * s;

    // 2. Normal damping.
    const double s_n = normal_stiffness(p.e_star, contact_radius);
    const double v_n = dot(v_rel, n);
    const double eta_n = -1.8257418583505538 * p.beta * std::sqrt(s_n * m_eff);
    const double normal_force = elastic - eta_n * v_n;

    // 3. The loads that bound friction and rolling.
    const double lammps = std::fabs(elastic + pull_off * r_eff);
    const double net = std::fabs(elastic);
    const double friction_load =
        edem_friction_load > 0.0 ? repulsive : (lammps_friction_load > 0.0 ? lammps : net);
    const double rolling_load =
        edem_rolling_load_d > 0.0 ? repulsive : (lammps_rolling_load_d > 0.0 ? lammps : net);
    const bool friction_here = (gap_friction > 0.0) | (overlap >= 0.0);

    // 4. Tangential spring rotated into the tangent plane (rotate_into_tangent_plane), Mindlin.
    const Vec3 v_t = v_rel - v_n * n;
    const Vec3 xi_old{xix[l], xiy[l], xiz[l]};
    const double before = norm2(xi_old);
    const Vec3 projected = xi_old - dot(xi_old, n) * n;
    const double after = norm2(projected);
    const Vec3 rotated = projected * std::sqrt(before / after);
    Vec3 xi = pick(before == 0.0, xi_old, pick(after == 0.0, Vec3{}, rotated));
    const double s_t = tangential_stiffness(p.g_star, contact_radius);
    const double damping_t = eta_n * p.tangential_damping_ratio;
    const double critical = p.friction * friction_load;
    xi += dt * v_t;
    const Vec3 trial = -s_t * xi - damping_t * v_t;
    const double magnitude2 = norm2(trial);
    const bool slides = magnitude2 > critical * critical;
    const Vec3 limited = trial * (critical / std::sqrt(magnitude2));  // trial *= ..., as Mindlin
    const Vec3 tangential = pick(slides, limited, trial);
    const Vec3 xi_slid = pick(s_t > 0.0, -limited / s_t, Vec3{});
    const Vec3 xi_new = pick(friction_here, pick(slides, xi_slid, xi), Vec3{});

    const Vec3 force = pick(friction_here, normal_force * n + tangential, normal_force * n);
    const Vec3 n_cross_t = cross(n, tangential);
    const Vec3 torque_i_t = -arm_i * n_cross_t;
    const Vec3 torque_j_t = -arm_j * n_cross_t;

    // 5. EDEM's rolling torque: along each particle's spin, or as dry friction (rolling_stick).
    const double resistance_i = p.rolling_friction * rolling_load * arm_i;
    const double resistance_j = p.rolling_friction * rolling_load * arm_j;
    // Selected rather than added as zero, which would turn a torque of -0 into +0.
    const bool explicit_rolling = explicit_rolling_model > 0.0;
    // The spin axes omega/|omega| (normalized_or_zero, as the scalar law takes them).
    const double spin_i = norm(omega_i), spin_j = norm(omega_j);
    const Vec3 axis_i = pick(spin_i > 0.0, omega_i / spin_i, Vec3{});
    const Vec3 axis_j = pick(spin_j > 0.0, omega_j / spin_j, Vec3{});
    const Vec3 rolled_i = torque_i_t + -resistance_i * axis_i;
    const Vec3 rolled_j = torque_j_t + -resistance_j * axis_j;
    const Vec3 torque_i = pick(friction_here, pick(explicit_rolling, rolled_i, torque_i_t), Vec3{});
    const Vec3 torque_j = pick(friction_here, pick(explicit_rolling, rolled_j, torque_j_t), Vec3{});
    const bool dry_rolling = (dry_rolling_model > 0.0) & friction_here;

    fx[l] = force.x;
    fy[l] = force.y;
    fz[l] = force.z;
    tix[l] = torque_i.x;
    tiy[l] = torque_i.y;
    tiz[l] = torque_i.z;
    tjx[l] = torque_j.x;
    tjy[l] = torque_j.y;
    tjz[l] = torque_j.z;
    rolling_i[l] = dry_rolling ? resistance_i : 0.0;
    rolling_j[l] = dry_rolling ? resistance_j : 0.0;
    new_xix[l] = xi_new.x;
    new_xiy[l] = xi_new.y;
    new_xiz[l] = xi_new.z;
    new_root[l] = s;
    lane_state[l] = static_cast<std::uint8_t>(in_range * (2 - settled));
  }
}

}  // namespace clod
