#pragma once
// The keys of a hole-forming experiment file (docs/holeform.md), one table per struct
// (io/key_table.hpp): the experiment reader reads them from here, so a key left out takes the
// struct's default, and a test checks docs/holeform.md's tables against them.
#include <vector>

#include "holeform/experiment.hpp"
#include "io/key_table.hpp"

namespace clod {

const KeyTable<HoleformExperiment>& experiment_keys();
const KeyTable<SeederParams>& seeder_keys();
const KeyTable<JawParams>& jaw_keys();
const KeyTable<HoleformBin>& bin_keys();
const KeyTable<HoleformAnalysis>& analysis_keys();
const KeyTable<HoleformOutput>& holeform_output_keys();

/// Every table as docs/holeform.md lists it, named as its marker there.
std::vector<KeyGroup> experiment_key_groups();

}  // namespace clod
