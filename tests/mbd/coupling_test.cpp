// DEM-MBD coupling through MuJoCo, against closed forms: a hinged plate under a force settles
// at the angle the spring law gives (and its mesh with it), a pre-tensioned jaw stays shut
// below its pre-load and opens by (load - pre-load) / k above it, driven joints move a mesh
// exactly as a rolling wheel, a free paddle hit by a stream of particles conserves the angular
// momentum of particles + paddle, and halving the coupling interval changes nothing that
// matters.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "geometry/shapes.hpp"
#include "mbd/coupling.hpp"
#include "support/scratch_path.hpp"
#include "support/two_body.hpp"

namespace clod {
namespace {

std::string write_mjcf(const std::string& name, const std::string& text) {
  const std::filesystem::path path = test::scratch_path(name);
  std::ofstream(path) << text;
  return path.string();
}

/// A plate mesh 0.1 m long along +x from the hinge at the origin, top face z = 0.
TriangleMesh plate_from_hinge() {
  PlateParams p;
  p.length = 0.1;
  p.width = 0.02;
  p.thickness = 0.004;
  TriangleMesh mesh = make_plate(p);
  for (Vec3& v : mesh.vertices) v.x += 0.05;
  return mesh;
}

MeshBody tool(TriangleMesh mesh) {
  MeshBody b;
  b.name = "tool";
  b.local = std::move(mesh);
  b.material = 1;
  return b;
}

const char* kHingedPlate = R"(<mujoco>
  <compiler angle="radian"/>
  <option timestep="1e-4" gravity="0 0 0"/>
  <worldbody>
    <body name="plate">
      <joint name="hinge" type="hinge" axis="0 1 0" stiffness="0.5" damping="0.02"/>
      <geom type="box" size="0.05 0.01 0.002" pos="0.05 0 0" mass="0.1"/>
    </body>
  </worldbody>
</mujoco>)";

TEST(MechanismCoupling, HingedPlateUnderAForceSettlesAtTheSpringAngle) {
  auto sim = test::make_simulation({test::soil(), test::steel()}, {}, {}, 2e-5);
  sim->add_mesh(tool(plate_from_hinge()));
  MujocoMechanism mbd(write_mjcf("plate.xml", kHingedPlate), {}, {});
  const int plate = mbd.body("plate");
  MechanismCoupling coupling(*sim, std::move(mbd), {{0, plate}}, 1e-4);
  // 5 N downwards through the centre of mass, 0.05 m from the hinge: k theta = F L cos(theta).
  const double k = 0.5, force = 5.0, arm = 0.05;
  coupling.set_external_wrench(plate, {0, 0, -force}, {});
  for (int s = 0; s < 25000; ++s) {
    sim->step();
    coupling.after_step();
  }
  double theta = 0.3;
  for (int it = 0; it < 50; ++it) {
    theta -= (k * theta - force * arm * std::cos(theta)) / (k + force * arm * std::sin(theta));
  }
  const double angle =
      coupling.mechanism().joint_state(coupling.mechanism().joint("hinge")).position;
  EXPECT_NEAR(angle, theta, 1e-4 * theta);
  // The mesh went with the body: its far corner (0.1, 0.01, 0) is now at 0.1 (cos, -sin).
  const MeshBody& mesh = sim->meshes()[0];
  double best = 1e9;
  for (const Vec3& w : mesh.world) {
    best = std::min(best, norm(w - Vec3{0.1 * std::cos(theta), 0.01, -0.1 * std::sin(theta)}));
  }
  EXPECT_LT(best, 1e-5);
}

const char* kJaw = R"(<mujoco>
  <compiler angle="radian"/>
  <option timestep="1e-4" gravity="0 0 0"/>
  <worldbody>
    <body name="jaw">
      <joint name="hinge" type="hinge" axis="0 1 0" stiffness="0.5" springref="-0.4"
             damping="0.02" limited="true" range="0 1.2" solreflimit="0.001 1"/>
      <geom type="box" size="0.05 0.01 0.002" pos="0.05 0 0" mass="0.1"/>
    </body>
  </worldbody>
</mujoco>)";

double jaw_angle_under(double torque) {
  auto sim = test::make_simulation({test::soil(), test::steel()}, {}, {}, 2e-5);
  MujocoMechanism mbd(write_mjcf("jaw.xml", kJaw), {}, {});
  const int jaw = mbd.body("jaw");
  MechanismCoupling coupling(*sim, std::move(mbd), {}, 1e-4);
  coupling.set_external_wrench(jaw, {}, {0, torque, 0});
  for (int s = 0; s < 25000; ++s) {
    sim->step();
    coupling.after_step();
  }
  return coupling.mechanism().joint_state(coupling.mechanism().joint("hinge")).position;
}

TEST(MechanismCoupling, PretensionedJawStaysShutBelowItsPreloadAndOpensAbove) {
  // Pre-load k * 0.4 = 0.2 N m holds the jaw on its stop at 0.
  EXPECT_LT(std::fabs(jaw_angle_under(0.15)), 2e-3) << "shut under 75 % of the pre-load";
  EXPECT_LT(std::fabs(jaw_angle_under(0.195)), 2e-3) << "shut under 97.5 % of the pre-load";
  EXPECT_NEAR(jaw_angle_under(0.30), (0.30 - 0.2) / 0.5, 2e-3) << "open by (M - M0) / k";
  EXPECT_NEAR(jaw_angle_under(1.0), 1.2, 5e-3) << "stopped at the opening limit (free: 1.6)";
}

const char* kJawOnArm = R"(<mujoco>
  <compiler angle="radian"/>
  <option timestep="1e-4" gravity="0 0 0"/>
  <worldbody>
    <body name="arm">
      <joint name="spin" type="hinge" axis="0 1 0" stiffness="100"/>
      <geom type="box" size="0.05 0.01 0.002" pos="0.05 0 0" mass="1"/>
      <body name="jaw" pos="0.1 0 0">
        <joint name="hinge" type="hinge" axis="0 1 0" stiffness="100"/>
        <geom type="box" size="0.02 0.01 0.002" pos="0.02 0 0" mass="0.1"/>
      </body>
    </body>
  </worldbody>
</mujoco>)";

TEST(MechanismCoupling, SoilTorqueOnAJointIsTheWrenchesMomentAboutItsAxis) {
  // 5 N down through the jaw's centre of mass (0.12, 0, 0) and 0.1 N m about y: about the jaw's
  // hinge at x = 0.1 that is 0.02 x 5 + 0.1 = 0.2 N m, about the arm's at the origin
  // 0.12 x 5 + 0.1 = 0.7 N m (r x F along +y); a wrench on the arm alone moves only the arm's.
  auto sim = test::make_simulation({test::soil(), test::steel()}, {}, {}, 2e-5);
  MujocoMechanism mbd(write_mjcf("arm.xml", kJawOnArm), {}, {});
  const int jaw = mbd.body("jaw"), arm = mbd.body("arm");
  MechanismCoupling coupling(*sim, std::move(mbd), {}, 1e-4);
  const auto one_exchange = [&] {  // 5 DEM steps of 2e-5 s: one coupling interval
    for (int s = 0; s < 5; ++s) {
      sim->step();
      coupling.after_step();
    }
  };
  coupling.set_external_wrench(jaw, {0, 0, -5.0}, {0, 0.1, 0});
  one_exchange();
  const MujocoMechanism& m = coupling.mechanism();
  EXPECT_NEAR(m.applied_joint_force(m.joint("hinge")), 0.2, 1e-4);
  EXPECT_NEAR(m.applied_joint_force(m.joint("spin")), 0.7, 1e-4);
  coupling.set_external_wrench(jaw, {}, {});
  coupling.set_external_wrench(arm, {0, 0, -5.0}, {});
  one_exchange();
  EXPECT_NEAR(m.applied_joint_force(m.joint("hinge")), 0.0, 1e-12);
  EXPECT_NEAR(m.applied_joint_force(m.joint("spin")), 0.25, 1e-4);
}

const char* kWheel = R"(<mujoco>
  <compiler angle="radian"/>
  <option timestep="1e-4"/>
  <worldbody>
    <body name="wheel" pos="0 0 0.2">
      <joint name="travel" type="slide" axis="1 0 0"/>
      <joint name="spin" type="hinge" axis="0 1 0"/>
      <geom type="cylinder" size="0.2 0.01" euler="1.5708 0 0" mass="2"/>
    </body>
  </worldbody>
</mujoco>)";

TEST(MechanismCoupling, DrivenJointsMoveTheMeshAsARollingWheel) {
  auto sim = test::make_simulation({test::soil(), test::steel()}, {}, {}, 2e-5, {0, 0, -9.81});
  // A plate hanging at the rim under the hub: local point (0, 0, 0) is the contact point.
  sim->add_mesh(tool(plate_from_hinge()));
  const double v = 0.5, radius = 0.2, omega = v / radius;
  MujocoMechanism mbd(write_mjcf("wheel.xml", kWheel), {0, 0, -9.81},
                      {{"travel", v, 0.0}, {"spin", omega, 0.0}});
  const int wheel = mbd.body("wheel");
  MechanismCoupling coupling(*sim, std::move(mbd), {{0, wheel}}, 2e-4);
  for (int s = 0; s < 10000; ++s) {
    sim->step();
    coupling.after_step();
  }
  const double t = sim->time();
  // Rolling without slip along +x with the axle along +y: the wheel turns about +y by
  // omega t; a point starting at the origin (under the hub) goes round the hub.
  const double a = omega * t;
  const Vec3 hub{v * t, 0, radius};
  const Vec3 expected = hub + Vec3{-radius * std::sin(a), 0, -radius * std::cos(a)};
  const MeshBody& mesh = sim->meshes()[0];
  const Vec3 moved = mesh.pose.position + rotate(mesh.pose.orientation, Vec3{});
  EXPECT_LT(norm(moved - expected), 1e-6) << moved.x << " " << moved.z;
  // The velocity the contacts use is that of the wheel: zero at the rim's lowest point when
  // it is there, v (1 + cos) in general.
  const Vec3 u = mesh.velocity.at(moved);
  const Vec3 expected_u = Vec3{v, 0, 0} + cross(Vec3{0, omega, 0}, moved - hub);
  EXPECT_LT(norm(u - expected_u), 1e-6);
}

// A paddle on a free hinge about z (no gravity, no spring) and a stream of soil spheres fired
// at it. Returns the angular momentum about the hinge axis before and after, and the paddle's
// final rate.
struct PaddleRun {
  double before = 0.0, after = 0.0, paddle_rate = 0.0;
};

const char* kPaddle = R"(<mujoco>
  <compiler angle="radian"/>
  <option timestep="2e-5" gravity="0 0 0"/>
  <worldbody>
    <body name="paddle">
      <joint name="hinge" type="hinge" axis="0 0 1"/>
      <geom type="box" size="0.02 0.001 0.01" pos="0.04 0 0" mass="2e-4"/>
    </body>
  </worldbody>
</mujoco>)";

PaddleRun paddle_run(double interval) {
  Interaction in;
  in.restitution = 0.5;
  in.static_friction = 0.4;
  in.rolling_friction = 0.0;  // rolling torques do not conserve angular momentum (EDEM's model)
  auto sim = test::make_simulation({test::soil(), test::steel()}, in, {}, 1e-5);
  PlateParams p;
  p.length = 0.04;
  p.width = 0.02;
  p.thickness = 0.002;
  TriangleMesh mesh = make_plate(p);
  for (Vec3& x : mesh.vertices) x = Vec3{x.x + 0.04, x.z, -x.y};  // face +y at y = 0, x 0.02-0.06
  sim->add_mesh(tool(std::move(mesh)));
  const double r = 1e-3;
  for (int k = 0; k < 6; ++k) {
    sim->add_particle(test::sphere({0.025 + 0.006 * k, 0.003 + 0.002 * k, 0.004 * (k % 3 - 1)}, r,
                                   {0.02 * (k % 2), -0.6, 0}, {0, 0, 30.0 * (k % 3)}));
  }
  MujocoMechanism mbd(write_mjcf("paddle.xml", kPaddle), {}, {});
  const int paddle = mbd.body("paddle");
  const int hinge = mbd.joint("hinge");
  MechanismCoupling coupling(*sim, std::move(mbd), {{0, paddle}}, interval);
  auto momentum = [&] {
    const Particles& q = sim->particles();
    double l = 0.0;
    for (std::size_t i = 0; i < q.size(); ++i) {
      const double m = 1.0 / q.inv_mass[i];
      l += m * cross(q.position[i], q.velocity[i]).z + q.angular_velocity[i].z / q.inv_inertia[i];
    }
    const MujocoMechanism& mech = coupling.mechanism();
    return l + mech.joint_inertia(hinge) * mech.joint_state(hinge).velocity;
  };
  PaddleRun run;
  run.before = momentum();
  for (int s = 0; s < 3000; ++s) {  // 30 ms: all six hit and bounce off
    sim->step();
    coupling.after_step();
  }
  EXPECT_EQ(sim->active_mesh_contacts(), 0u) << "all bounced off by now";
  run.after = momentum();
  run.paddle_rate = coupling.mechanism().joint_state(hinge).velocity;
  return run;
}

TEST(MechanismCoupling, PaddleHitByAParticleStreamConservesAngularMomentum) {
  const PaddleRun run = paddle_run(1e-4);
  EXPECT_GT(std::fabs(run.paddle_rate), 1.0) << "the hits set the paddle turning";
  // Measured 3.4e-7 relative; a wrench about the wrong point or in the wrong frame is off by
  // tens of per cent.
  std::printf("angular momentum after / before - 1 = %.3g, paddle rate %.4g rad/s\n",
              run.after / run.before - 1.0, run.paddle_rate);
  EXPECT_NEAR(run.after / run.before, 1.0, 1e-5);
}

TEST(MechanismCoupling, HalvingTheCouplingIntervalChangesTheResultLittle) {
  const double coarse = paddle_run(4e-4).paddle_rate;
  const double medium = paddle_run(2e-4).paddle_rate;
  const double fine = paddle_run(1e-4).paddle_rate;
  // The error shrinks with the interval (first order) and is already small at 0.4 ms.
  std::printf("paddle rate at 0.4 / 0.2 / 0.1 ms: %.6g %.6g %.6g\n", coarse, medium, fine);
  EXPECT_NEAR(medium / fine, 1.0, 0.01);
  EXPECT_LT(std::fabs(medium - fine), std::fabs(coarse - fine) + 1e-12);
}

}  // namespace
}  // namespace clod
