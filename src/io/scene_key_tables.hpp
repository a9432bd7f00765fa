#pragma once
// The keys of a scene file, one table per struct (io/key_table.hpp): the scene reader reads
// them from here, so a key left out takes the struct's default, and a test checks that
// docs/scene.md lists the same keys, units and defaults (its tables are marked
// <!-- keys: NAME --> with the names of scene_key_groups()).
#include <vector>

#include "contact/material_table.hpp"
#include "io/key_table.hpp"
#include "io/scene_spec.hpp"
#include "neighbor/domain.hpp"
#include "particles/factory.hpp"

namespace clod {

const KeyTable<SimulationSpec>& simulation_keys();
const KeyTable<StopSpec>& stop_keys();
const KeyTable<ClogSpec>& clog_keys();
const KeyTable<RelaxSpec>& relax_keys();
const KeyTable<Domain>& domain_keys();
const KeyTable<Material>& material_keys();
const KeyTable<Interaction>& interaction_keys();
const KeyTable<MeshSpec>& mesh_keys();
const KeyTable<MeshSpec>& rotate_keys();
const KeyTable<PrescribedMotion>& translation_keys();
const KeyTable<PrescribedMotion>& rotation_keys();
const KeyTable<RollingWheelSpec>& rolling_keys();
const KeyTable<ParticleSourceSpec>& single_particle_keys();
const KeyTable<ParticleSourceSpec>& particle_box_keys();
const KeyTable<ParticleSourceSpec>& particle_csv_keys();
const KeyTable<FactorySpec>& factory_keys();
const KeyTable<OutputSpec>& output_keys();
const KeyTable<SectionSpec>& section_keys();
const KeyTable<MechanismSpec>& mechanism_keys();
const KeyTable<JointDriveSpec>& drive_keys();

/// Every table as docs/scene.md lists it, named as its marker there.
std::vector<KeyGroup> scene_key_groups();

}  // namespace clod
