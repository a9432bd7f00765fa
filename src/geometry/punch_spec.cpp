#include "geometry/punch_spec.hpp"

#include <stdexcept>

namespace clod {

namespace {

const char* mapping_name(BionicMapping m) {
  return m == BionicMapping::equal ? "equal" : "stretched";
}

double number_of(const std::string& key, const PunchValue& value) {
  if (const double* v = std::get_if<double>(&value)) return *v;
  throw std::invalid_argument(key + ": expected a number, got '" + std::get<std::string>(value) +
                              "'");
}

std::string word_of(const std::string& key, const PunchValue& value) {
  if (const std::string* v = std::get_if<std::string>(&value)) return *v;
  throw std::invalid_argument(key + ": expected a word, got a number");
}

int count_of(const std::string& key, const PunchValue& value) {
  const double v = number_of(key, value);
  if (v != static_cast<double>(static_cast<int>(v)))
    throw std::invalid_argument(key + ": expected a whole number");
  return static_cast<int>(v);
}

}  // namespace

const char* punch_kind_name(PunchKind kind) {
  switch (kind) {
    case PunchKind::square:
      return "square";
    case PunchKind::cone:
      return "cone";
    default:
      return "bionic";
  }
}

std::optional<PunchKind> punch_kind_from_name(const std::string& name) {
  const std::string bare = name.rfind("punch-", 0) == 0 ? name.substr(6) : name;
  for (PunchKind k : {PunchKind::square, PunchKind::cone, PunchKind::bionic})
    if (bare == punch_kind_name(k)) return k;
  return std::nullopt;
}

PunchDimensions& PunchSpec::size() {
  return kind == PunchKind::square ? square.size
         : kind == PunchKind::cone ? cone.size
                                   : bionic.size;
}

const PunchDimensions& PunchSpec::size() const {
  return kind == PunchKind::square ? square.size
         : kind == PunchKind::cone ? cone.size
                                   : bionic.size;
}

std::vector<std::string> punch_keys(PunchKind kind) {
  switch (kind) {
    case PunchKind::square:
      return {"length", "width", "thickness", "tip_length", "tip_width"};
    case PunchKind::cone:
      return {"length", "width", "thickness", "tip_length", "tip_width", "segments"};
    default:
      return {"length", "width", "thickness", "mapping", "tip_width", "tip_thickness", "stations"};
  }
}

void set_punch_parameter(PunchSpec& spec, const std::string& key, const PunchValue& value) {
  PunchDimensions& d = spec.size();
  if (key == "length") {
    d.length = number_of(key, value);
  } else if (key == "width") {
    d.width = number_of(key, value);
  } else if (key == "thickness") {
    d.thickness = number_of(key, value);
  } else if (spec.kind == PunchKind::square && key == "tip_length") {
    spec.square.tip_length = number_of(key, value);
  } else if (spec.kind == PunchKind::square && key == "tip_width") {
    spec.square.tip_width = number_of(key, value);
  } else if (spec.kind == PunchKind::cone && key == "tip_length") {
    spec.cone.tip_length = number_of(key, value);
  } else if (spec.kind == PunchKind::cone && key == "tip_width") {
    spec.cone.tip_width = number_of(key, value);
  } else if (spec.kind == PunchKind::cone && key == "segments") {
    spec.cone.segments = count_of(key, value);
  } else if (spec.kind == PunchKind::bionic && key == "mapping") {
    const std::string m = word_of(key, value);
    if (m == "equal") {
      spec.bionic.mapping = BionicMapping::equal;
    } else if (m == "stretched") {
      spec.bionic.mapping = BionicMapping::stretched;
    } else {
      throw std::invalid_argument("mapping: unknown mapping '" + m + "'; use equal or stretched");
    }
  } else if (spec.kind == PunchKind::bionic && key == "tip_width") {
    spec.bionic.tip_width = number_of(key, value);
  } else if (spec.kind == PunchKind::bionic && key == "tip_thickness") {
    spec.bionic.tip_thickness = number_of(key, value);
  } else if (spec.kind == PunchKind::bionic && key == "stations") {
    spec.bionic.stations = count_of(key, value);
  } else {
    std::string keys;
    for (const std::string& k : punch_keys(spec.kind)) keys += " " + k;
    throw std::invalid_argument(key + ": not a parameter of the " +
                                std::string(punch_kind_name(spec.kind)) +
                                " punch; it takes:" + keys);
  }
}

std::vector<std::pair<std::string, PunchValue>> punch_parameters(const PunchSpec& spec) {
  const PunchDimensions& d = spec.size();
  std::vector<std::pair<std::string, PunchValue>> p{
      {"length", d.length}, {"width", d.width}, {"thickness", d.thickness}};
  switch (spec.kind) {
    case PunchKind::square:
      p.emplace_back("tip_length", spec.square.tip_length);
      p.emplace_back("tip_width", spec.square.tip_width);
      break;
    case PunchKind::cone:
      p.emplace_back("tip_length", spec.cone.tip_length.value_or(d.length));
      p.emplace_back("tip_width", spec.cone.tip_width);
      p.emplace_back("segments", static_cast<double>(spec.cone.segments));
      break;
    case PunchKind::bionic:
      p.emplace_back("mapping", std::string(mapping_name(spec.bionic.mapping)));
      p.emplace_back("tip_width", spec.bionic.tip_width);
      p.emplace_back("tip_thickness", spec.bionic.tip_thickness.value_or(d.thickness));
      p.emplace_back("stations", static_cast<double>(spec.bionic.stations));
      break;
  }
  return p;
}

TriangleMesh make_punch(const PunchSpec& spec) {
  switch (spec.kind) {
    case PunchKind::square:
      return make_square_punch(spec.square);
    case PunchKind::cone:
      return make_cone_punch(spec.cone);
    default:
      return make_bionic_punch(spec.bionic);
  }
}

}  // namespace clod
