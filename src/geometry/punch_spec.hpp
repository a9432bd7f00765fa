#pragma once
// One hole-forming punch as data: its kind and its parameters, set by the keys that scene
// files (`shape: {kind: punch-cone, tip_width: 0.012}`), `clod shape` (--tip-width) and the
// hole-forming experiment's `devices:` entries spell, so that all three read a punch the same
// way and the defaults live once, in the parameter structs of geometry/shapes.hpp.
#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "geometry/shapes.hpp"
#include "geometry/triangle_mesh.hpp"

namespace clod {

enum class PunchKind { square, cone, bionic };

/// "square", "cone", "bionic".
const char* punch_kind_name(PunchKind kind);
/// The kind named "square", "cone" or "bionic" (also "punch-square", ...); nullopt otherwise.
std::optional<PunchKind> punch_kind_from_name(const std::string& name);

/// A parameter's value: a number (metres, or a count) or a word (the bionic's mapping).
using PunchValue = std::variant<double, std::string>;

struct PunchSpec {
  PunchKind kind = PunchKind::square;
  SquarePunchParams square;
  ConePunchParams cone;
  BionicPunchParams bionic;

  PunchDimensions& size();
  const PunchDimensions& size() const;
};

/// The keys `kind` takes, in the order docs/shapes.md lists them.
std::vector<std::string> punch_keys(PunchKind kind);

/// Sets one parameter. Throws std::invalid_argument naming the key when the kind does not take
/// it (listing those it does), when a number is given for a word or the reverse, or for an
/// unknown word. Ranges are checked by make_punch.
void set_punch_parameter(PunchSpec& spec, const std::string& key, const PunchValue& value);

/// Every parameter of the spec's kind with the value it is made with (defaults that follow the
/// dimensions, such as the cone's tapered length, resolved), in punch_keys order: what a pass
/// scene writes so that it records the reading it ran.
std::vector<std::pair<std::string, PunchValue>> punch_parameters(const PunchSpec& spec);

/// The punch's mesh (root face at z = 0, tip at z = −length; docs/shapes.md).
TriangleMesh make_punch(const PunchSpec& spec);

}  // namespace clod
