#include "io/scene_key_tables.hpp"

#include <climits>

namespace clod {

using keys::by_hand;
using keys::choice;
using keys::degrees;
using keys::derived;
using keys::flag;
using keys::number;
using keys::required;
using keys::text;
using keys::vector;
using keys::whole;
constexpr KeyCheck kAny = KeyCheck::kAny;
constexpr KeyCheck kPositive = KeyCheck::kPositive;
constexpr KeyCheck kNonNegative = KeyCheck::kNonNegative;

const KeyTable<SimulationSpec>& simulation_keys() {
  using S = SimulationSpec;
  static const KeyTable<S> table = {
      required(number("end_time", &S::end_time, "s", kPositive, "simulated time to run")),
      by_hand<S>("time_step", "s", "auto", "fixed time step, or auto"),
      number("rayleigh_fraction", &S::rayleigh_fraction, "-", kPositive,
             "fraction of the Rayleigh time used by auto"),
      flag("allow_large_time_step", &S::allow_large_time_step,
           "accept a time step above 40 % of the Rayleigh time"),
      vector("gravity", &S::gravity, "m/s^2", "gravitational acceleration"),
      keys::seed("seed", &S::seed, "seeds the random generators"),
      number("skin", &S::skin, "m", kNonNegative, "neighbour-list skin; 0 = adaptive"),
      whole("sort_every", &S::sort_every, 1, 1000000, "rebuilds",
            "sort particles by cell every this many rebuilds"),
      by_hand<S>("stop", "-", "none", "end once settled (simulation.stop)"),
      number("initial_overlap", &S::initial_overlap, "-", kPositive,
             "deepest starting overlap, a fraction of the radius"),
      by_hand<S>("relax_overlaps", "-", "none", "accept deeper overlaps and push them apart"),
      number("max_step_motion", &S::max_step_motion, "-", kNonNegative,
             "fraction of its radius a particle may move in a step; 0 = no check"),
      number("max_energy_gain", &S::max_energy_gain, "-", kNonNegative,
             "kinetic energy over the energy put in that stops a run; 0 = no check"),
  };
  return table;
}

const KeyTable<StopSpec>& stop_keys() {
  using S = StopSpec;
  static const KeyTable<S> table = {
      number("kinetic_energy", &S::kinetic_energy, "J", kNonNegative,
             "settled below this total kinetic energy"),
      number("kinetic_energy_per_particle", &S::kinetic_energy_per_particle, "J", kNonNegative,
             "settled below this kinetic energy per particle"),
      number("after", &S::after, "s", kNonNegative, "not settled before this time"),
      number("check_interval", &S::check_interval, "s", kNonNegative,
             "time between checks; 0 = 1 % of end_time"),
      number("creep_speed", &S::creep_speed, "m/s", kNonNegative,
             "settled also needs the median particle speed below this; 0 = off"),
      by_hand<S>("clog", "-", "none", "end a run whose funnel stopped discharging"),
  };
  return table;
}

const KeyTable<ClogSpec>& clog_keys() {
  using S = ClogSpec;
  static const KeyTable<S> table = {
      by_hand<S>("mesh", "-", "required unless box", "the region: this mesh's bounding box"),
      by_hand<S>("box", "m", "required unless mesh", "the region: {min, max}"),
      number("window", &S::window, "s", kPositive, "how long the mass must stay"),
      number("residue", &S::residue, "-", kNonNegative,
             "fraction of all particle mass the region may keep"),
      number("min_discharge", &S::min_discharge, "-", kPositive,
             "a region losing less than this fraction over window is not discharging"),
  };
  return table;
}

const KeyTable<RelaxSpec>& relax_keys() {
  using S = RelaxSpec;
  static const KeyTable<S> table = {
      required(number("time", &S::time, "s", kPositive, "until when speeds are capped")),
      number("max_speed", &S::max_speed, "m/s", kPositive, "the speed cap"),
  };
  return table;
}

namespace {

void read_periodic(const YamlReader& r, Domain& d) {
  const YamlReader p = r.child("periodic");
  if (!p.is_sequence() || p.size() != 3) p.fail("expected three booleans [x, y, z]");
  for (std::size_t a = 0; a < 3; ++a) {
    bool v;
    if (!YAML::convert<bool>::decode(p.node()[a], v)) p.at(a).fail("expected true or false");
    d.periodic[a] = v;
  }
}

std::string show_periodic(const Domain& d) {
  std::string out = "[";
  for (std::size_t a = 0; a < 3; ++a)
    out += std::string(a ? ", " : "") + (d.periodic[a] ? "true" : "false");
  return out + "]";
}

}  // namespace

const KeyTable<Domain>& domain_keys() {
  using S = Domain;
  static const KeyTable<S> table = {
      required(vector("min", &S::min, "m", "the box's low corner")),
      required(vector("max", &S::max, "m", "the box's high corner")),
      {"periodic", "-", "periodic axes", read_periodic, show_periodic, ""},
  };
  return table;
}

const KeyTable<Material>& material_keys() {
  using S = Material;
  static const KeyTable<S> table = {
      required(number("density", &S::density, "kg/m^3", kPositive, "material density")),
      required(number("shear_modulus", &S::shear_modulus, "Pa", kPositive, "G")),
      required(number("poisson", &S::poisson, "-", kAny, "Poisson's ratio, in (-1, 0.5)")),
  };
  return table;
}

const KeyTable<Interaction>& interaction_keys() {
  using S = Interaction;
  const std::vector<std::pair<std::string, FrictionLoad>> loads = {
      {"edem", FrictionLoad::kEdem},
      {"lammps", FrictionLoad::kLammps},
      {"net", FrictionLoad::kNet}};
  const std::string load_hint =
      "edem (4 E* a^3 / (3 R*)), lammps (|F + 6 pi gamma R*|) or net (|F|)";
  static const KeyTable<S> table = {
      by_hand<S>("materials", "-", keys::kRequired, "[a, b]"),
      required(number("restitution", &S::restitution, "-", kPositive,
                      "coefficient of restitution, in (0, 1]")),
      number("static_friction", &S::static_friction, "-", kNonNegative, "Coulomb friction"),
      number("rolling_friction", &S::rolling_friction, "-", kNonNegative,
             "rolling friction coefficient"),
      choice("rolling_model", &S::rolling,
             {{"edem", RollingModel::kConstantTorqueEdem},
              {"constant_torque", RollingModel::kConstantTorqueEdem},
              {"relative", RollingModel::kConstantTorqueRelative},
              {"cdt", RollingModel::kConstantTorqueRelative},
              {"epsd", RollingModel::kEpsd},
              {"none", RollingModel::kNone}},
             "model", "edem, relative, epsd or none", "rolling resistance model"),
      number("rolling_damping", &S::rolling_damping, "-", kNonNegative,
             "EPSD viscous damping ratio"),
      number("surface_energy", &S::surface_energy, "J/m^2", kNonNegative,
             "JKR surface energy; 0 = no cohesion"),
      choice("friction_load", &S::friction_load, loads, "load", load_hint,
             "edem for jkr, lammps for jkr_hysteretic", "load bounding a cohesive pair's friction"),
      flag("gap_friction", &S::gap_friction, "friction also in JKR's attractive range"),
      choice("rolling_load", &S::rolling_load, loads, "load", load_hint, "the friction load",
             "load bounding a cohesive pair's rolling torque"),
      flag("rolling_stick", &S::rolling_stick, "edem rolling torque that can hold"),
      choice("cohesion", &S::cohesion,
             {{"jkr", CohesionModel::kJkr},
              {"jkr_hysteretic", CohesionModel::kJkrHysteretic},
              {"none", CohesionModel::kNone}},
             "model", "jkr, jkr_hysteretic or none", "cohesion model"),
  };
  return table;
}

const KeyTable<MeshSpec>& mesh_keys() {
  using S = MeshSpec;
  static const KeyTable<S> table = {
      by_hand<S>("name", "-", "meshK", "the name in forces.csv (K: its place in the list)"),
      by_hand<S>("stl", "-", "required unless shape", "an STL file"),
      number("scale", &S::scale, "-", kPositive, "STL coordinates x scale = metres"),
      by_hand<S>("shape", "-", "required unless stl", "a generated shape"),
      required(text("material", &S::material, "its material")),
      by_hand<S>("rotate", "-", "none", "a rotation, applied first (meshes.rotate)"),
      vector("translate", &S::translate, "m", "applied after rotate"),
      vector("reference_point", &S::reference_point, "m", "torques are about this point"),
      choice("check", &S::check,
             {{"auto", std::string("auto")},
              {"closed", std::string("closed")},
              {"surface", std::string("surface")},
              {"none", std::string("none")}},
             "check", "closed, surface, none or auto", "the mesh check"),
      by_hand<S>("motion", "-", "fixed", "a prescribed motion"),
  };
  return table;
}

const KeyTable<MeshSpec>& rotate_keys() {
  using S = MeshSpec;
  static const KeyTable<S> table = {
      by_hand<S>("axis", "-", keys::kRequired, "the rotation axis (any length but zero)"),
      required(degrees("angle_deg", &S::rotate_angle, kAny, "the angle about it")),
      vector("about", &S::rotate_about, "m", "a point of the axis"),
  };
  return table;
}

namespace {

// The times every motion but a table has.
template <class S>
void add_motion_times(KeyTable<S>& table) {
  table.push_back(
      number("start_time", &S::start_time, "s", kNonNegative, "the tool rests before this time"));
  table.push_back(
      number("stop_time", &S::stop_time, "s", kNonNegative, "the tool rests after this time"));
}

}  // namespace

const KeyTable<PrescribedMotion>& translation_keys() {
  using S = PrescribedMotion;
  static const KeyTable<S> table = [] {
    KeyTable<S> t = {
        by_hand<S>("type", "-", keys::kRequired, "translation"),
        required(vector("velocity", &S::velocity, "m/s", "the tool's velocity")),
    };
    add_motion_times(t);
    return t;
  }();
  return table;
}

const KeyTable<PrescribedMotion>& rotation_keys() {
  using S = PrescribedMotion;
  static const KeyTable<S> table = [] {
    KeyTable<S> t = {
        by_hand<S>("type", "-", keys::kRequired, "rotation"),
        by_hand<S>("axis", "-", keys::kRequired, "the rotation axis (any length but zero)"),
        vector("pivot", &S::pivot, "m", "a point of the axis at start_time"),
        by_hand<S>("angular_speed", "rad/s", "required unless rpm", "right-handed about axis"),
        by_hand<S>("rpm", "1/min", "required unless angular_speed", "the same in turns"),
        vector("velocity", &S::velocity, "m/s", "the axis also translates"),
    };
    add_motion_times(t);
    return t;
  }();
  return table;
}

const KeyTable<RollingWheelSpec>& rolling_keys() {
  using S = RollingWheelSpec;
  static const KeyTable<S> table = [] {
    KeyTable<S> t = {
        by_hand<S>("type", "-", keys::kRequired, "rolling"),
        required(vector("velocity", &S::velocity, "m/s", "the axle's velocity")),
        required(vector("hub", &S::hub, "m", "a point of the axle")),
        required(number("radius", &S::radius, "m", kPositive, "hub to rim")),
        vector("axle", &S::axle, "-", "the wheel's axis"),
        number("slip", &S::slip, "-", kAny, "omega = (1 + slip) |v| / radius"),
    };
    add_motion_times(t);
    return t;
  }();
  return table;
}

const KeyTable<ParticleSourceSpec>& single_particle_keys() {
  using S = ParticleSourceSpec;
  static const KeyTable<S> table = {
      required(text("material", &S::material, "its material")),
      required(number("radius", &S::radius, "m", kPositive, "its radius")),
      required(vector("position", &S::position, "m", "its centre")),
      vector("velocity", &S::velocity, "m/s", "initial velocity"),
      vector("angular_velocity", &S::angular_velocity, "rad/s", "initial spin"),
      whole("tag", &S::tag, INT_MIN, INT_MAX, "-", "a label in the output"),
  };
  return table;
}

const KeyTable<ParticleSourceSpec>& particle_box_keys() {
  using S = ParticleSourceSpec;
  static const KeyTable<S> table = {
      by_hand<S>("box", "m", keys::kRequired, "{min, max}"),
      by_hand<S>("count", "-", keys::kRequired, "how many particles"),
      required(text("material", &S::material, "their material")),
      by_hand<S>("radius", "m", keys::kRequired, "a number or a distribution"),
      vector("velocity", &S::velocity, "m/s", "initial velocity"),
      whole("tag", &S::tag, INT_MIN, INT_MAX, "-", "a label in the output"),
      by_hand<S>("seed", "-", "derived from simulation.seed", "of the box's placement"),
  };
  return table;
}

const KeyTable<ParticleSourceSpec>& particle_csv_keys() {
  using S = ParticleSourceSpec;
  static const KeyTable<S> table = {
      by_hand<S>("csv", "-", keys::kRequired, "the file, relative to the scene"),
      derived(text("material", &S::material, "every row's material"), "the file's"),
      derived(whole("tag", &S::tag, INT_MIN, INT_MAX, "-", "every row's tag"), "the file's"),
  };
  return table;
}

const KeyTable<FactorySpec>& factory_keys() {
  using S = FactorySpec;
  static const KeyTable<S> table = {
      by_hand<S>("name", "-", "factoryK", "named in messages (K: its place in the list)"),
      by_hand<S>("region", "m", keys::kRequired, "box, rectangle or disc"),
      by_hand<S>("material", "-", keys::kRequired, "the particles' material"),
      by_hand<S>("radius", "m", keys::kRequired, "a number or a distribution"),
      by_hand<S>("count", "-", "required unless mass", "particles to insert"),
      derived(number("mass", &S::mass, "kg", kNonNegative, "mass to insert"),
              "required unless count"),
      number("rate", &S::rate, "1/s or kg/s", kNonNegative,
             "insertion rate; 0 = everything at once"),
      number("start_time", &S::start_time, "s", kNonNegative, "first insertion"),
      vector("velocity", &S::velocity, "m/s", "initial velocity"),
      whole("tag", &S::tag, INT_MIN, INT_MAX, "-", "a label in the output"),
      by_hand<S>("seed", "-", "derived from simulation.seed", "of the placement"),
  };
  return table;
}

const KeyTable<OutputSpec>& output_keys() {
  using S = OutputSpec;
  static const KeyTable<S> table = {
      number("interval", &S::interval, "s", kNonNegative,
             "time between frames; 0 = first and last state"),
      flag("particles_csv", &S::particles_csv, "DIR/particles.csv"),
      flag("vtk", &S::vtk, "DIR/particles.pvd and its frames"),
      flag("forces_csv", &S::forces_csv, "DIR/forces.csv"),
      number("checkpoint_interval", &S::checkpoint_interval, "s", kNonNegative,
             "time between checkpoints; 0 = the final one only"),
      number("forces_interval", &S::forces_interval, "s", kNonNegative,
             "time between forces.csv rows; 0 = every frame"),
      number("vtk_interval", &S::vtk_interval, "s", kNonNegative,
             "time between VTK frames (an animation); 0 = with every frame"),
      by_hand<S>("section", "-", "none", "a slab written more often (output.section)"),
  };
  return table;
}

const KeyTable<SectionSpec>& section_keys() {
  using S = SectionSpec;
  static const KeyTable<S> table = {
      required(vector("min", &S::min, "m", "the slab's low corner")),
      required(vector("max", &S::max, "m", "the slab's high corner")),
      required(number("interval", &S::interval, "s", kPositive, "time between frames")),
  };
  return table;
}

const KeyTable<MechanismSpec>& mechanism_keys() {
  using S = MechanismSpec;
  static const KeyTable<S> table = {
      by_hand<S>("mjcf", "-", keys::kRequired, "the MJCF model, relative to the scene"),
      number("coupling_interval", &S::coupling_interval, "s", kNonNegative,
             "time between exchanges with MuJoCo; 0 = every step"),
      by_hand<S>("bodies", "-", keys::kRequired, "{MESH: BODY, ...}"),
      by_hand<S>("drives", "-", "none", "driven joints (mechanism.drives)"),
  };
  return table;
}

const KeyTable<JointDriveSpec>& drive_keys() {
  using S = JointDriveSpec;
  static const KeyTable<S> table = {
      required(text("joint", &S::joint, "the MJCF joint")),
      required(number("rate", &S::rate, "m/s or rad/s", kAny, "its prescribed rate")),
      number("start_time", &S::start_time, "s", kNonNegative, "it moves from this time"),
  };
  return table;
}

std::vector<KeyGroup> scene_key_groups() {
  return {
      {"simulation", describe(simulation_keys())},
      {"simulation.stop", describe(stop_keys())},
      {"simulation.stop.clog", describe(clog_keys())},
      {"simulation.relax_overlaps", describe(relax_keys())},
      {"domain", describe(domain_keys())},
      {"materials", describe(material_keys())},
      {"interactions", describe(interaction_keys())},
      {"meshes", describe(mesh_keys())},
      {"meshes.rotate", describe(rotate_keys())},
      {"motion.translation", describe(translation_keys())},
      {"motion.rotation", describe(rotation_keys())},
      {"motion.rolling", describe(rolling_keys())},
      {"particles.single", describe(single_particle_keys())},
      {"particles.box", describe(particle_box_keys())},
      {"particles.csv", describe(particle_csv_keys())},
      {"factories", describe(factory_keys())},
      {"output", describe(output_keys())},
      {"output.section", describe(section_keys())},
      {"mechanism", describe(mechanism_keys())},
      {"mechanism.drives", describe(drive_keys())},
  };
}

}  // namespace clod
