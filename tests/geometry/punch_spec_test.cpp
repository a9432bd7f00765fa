// The punches' key table: every key of every kind reaches its parameter, values of the wrong
// type and keys of another kind are refused naming the key, and the parameters a spec reports
// make the same punch again.
#include "geometry/punch_spec.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace clod {
namespace {

std::string message_of(PunchSpec& spec, const std::string& key, const PunchValue& value) {
  try {
    set_punch_parameter(spec, key, value);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(PunchSpec, KindsByName) {
  EXPECT_EQ(punch_kind_from_name("square"), PunchKind::square);
  EXPECT_EQ(punch_kind_from_name("punch-cone"), PunchKind::cone);
  EXPECT_EQ(punch_kind_from_name("bionic"), PunchKind::bionic);
  EXPECT_FALSE(punch_kind_from_name("wedge"));
  EXPECT_STREQ(punch_kind_name(PunchKind::cone), "cone");
}

TEST(PunchSpec, KeysReachTheirParameters) {
  PunchSpec s;
  s.kind = PunchKind::bionic;
  set_punch_parameter(s, "mapping", std::string("stretched"));
  set_punch_parameter(s, "tip_width", 0.004);
  set_punch_parameter(s, "tip_thickness", 0.02);
  set_punch_parameter(s, "stations", 32.0);
  set_punch_parameter(s, "length", 0.06);
  EXPECT_EQ(s.bionic.mapping, BionicMapping::stretched);
  EXPECT_EQ(s.bionic.tip_width, 0.004);
  EXPECT_EQ(s.bionic.tip_thickness, 0.02);
  EXPECT_EQ(s.bionic.stations, 32);
  EXPECT_EQ(s.bionic.size.length, 0.06);
  PunchSpec c;
  c.kind = PunchKind::cone;
  set_punch_parameter(c, "tip_length", 0.03);
  set_punch_parameter(c, "tip_width", 0.0);
  set_punch_parameter(c, "segments", 32.0);
  EXPECT_EQ(c.cone.tip_length, 0.03);
  EXPECT_EQ(c.cone.tip_width, 0.0);
  EXPECT_EQ(c.cone.segments, 32);
  PunchSpec q;
  set_punch_parameter(q, "tip_length", 0.0);
  set_punch_parameter(q, "tip_width", 0.01);
  EXPECT_EQ(q.square.tip_length, 0.0);
  EXPECT_EQ(q.square.tip_width, 0.01);
}

TEST(PunchSpec, RefusalsNameTheKey) {
  PunchSpec s;  // square
  EXPECT_NE(message_of(s, "mapping", std::string("equal"))
                .find("mapping: not a parameter of the "
                      "square punch; it takes: length"),
            std::string::npos);
  s.kind = PunchKind::bionic;
  EXPECT_NE(message_of(s, "mapping", std::string("diagonal")).find("use equal or stretched"),
            std::string::npos);
  EXPECT_NE(message_of(s, "mapping", 1.0).find("mapping: expected a word"), std::string::npos);
  EXPECT_NE(message_of(s, "tip_width", std::string("wide")).find("tip_width: expected a number"),
            std::string::npos);
  EXPECT_NE(message_of(s, "stations", 3.5).find("stations: expected a whole number"),
            std::string::npos);
  EXPECT_NE(message_of(s, "tip_length", 0.01).find("it takes: length width thickness mapping"),
            std::string::npos);
}

TEST(PunchSpec, ReportedParametersMakeThePunchAgain) {
  for (PunchKind kind : {PunchKind::square, PunchKind::cone, PunchKind::bionic}) {
    PunchSpec s;
    s.kind = kind;
    set_punch_parameter(s, "length", 0.05);  // the cone's taper follows it
    PunchSpec again;
    again.kind = kind;
    const auto parameters = punch_parameters(s);
    ASSERT_EQ(parameters.size(), punch_keys(kind).size());
    for (std::size_t k = 0; k < parameters.size(); ++k) {
      EXPECT_EQ(parameters[k].first, punch_keys(kind)[k]);
      set_punch_parameter(again, parameters[k].first, parameters[k].second);
    }
    const TriangleMesh a = make_punch(s), b = make_punch(again);
    EXPECT_EQ(a.vertices.size(), b.vertices.size()) << punch_kind_name(kind);
    EXPECT_EQ(signed_volume(a), signed_volume(b)) << punch_kind_name(kind);
  }
}

}  // namespace
}  // namespace clod
