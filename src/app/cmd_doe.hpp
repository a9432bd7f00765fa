// `clod doe`: design-of-experiments subcommands.
//
//   clod doe analyze TABLE.csv --factors X2,X3,X5,X7 --response angle
//       --model linear|interaction|quadratic [--error-from X8,X9,X10,X11]
//       [--reduce] [--target 39.37] [--bounds -2,2] [--json]
//   clod doe design pb|ccd|bbd|factorial --factors N|names [--runs 12]
//       [--alpha rotatable|face|VALUE] [--center K] [--fraction P] [--seed S]
//       [--randomize] [--levels name:low:high,...] --out FILE.csv
//
// See docs/doe.md.
#pragma once

#include <CLI/CLI.hpp>

namespace clod {

// Adds the `doe` subcommand (with `analyze` and `design`) to `app`. A bad table or option
// is a doe::Error, an InputError (exit 2).
void register_doe_command(CLI::App& app);

}  // namespace clod
