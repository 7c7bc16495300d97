// The omgidl schemas a recording carries (idl_schema.hpp): comments and preprocessor lines go,
// strings keep their slashes, a type's text holds its file and what that includes, each once;
// every topic of the catalog has one. That Foxglove's parser reads them and decodes the recorded
// CDR with them is checked by tests/node/check_mcap.mjs in the record integration test.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "helix_dds/topic_catalog.hpp"
#include "idl_schema.hpp"

namespace helix::record {
namespace {

std::size_t occurrences(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(IdlSchema, StripsCommentsAndPreprocessorLinesKeepingStrings) {
  std::vector<std::string> includes;
  const std::string text =
      "// head\n#ifndef X\n#include \"common.idl\"\nmodule m { /* a\n b */\n"
      "  const string P = \"a//b\";  // tail\n\n  struct S { long x; };\n};\n#endif\n";
  EXPECT_EQ(strip_idl(text, includes),
            "module m {\n  const string P = \"a//b\";\n  struct S { long x; };\n};\n");
  EXPECT_EQ(includes, std::vector<std::string>{"common.idl"});
}

TEST(IdlSchema, ATypeCarriesItsFileAndItsIncludesOnce) {
  const std::string plan = idl_schema("helix::PlannedTrajectory");
  // planning.idl includes common.idl and library.idl (which includes common.idl again).
  EXPECT_EQ(occurrences(plan, "struct Time {"), 1u);
  EXPECT_EQ(occurrences(plan, "struct ManeuverPrimitive {"), 1u);
  EXPECT_EQ(occurrences(plan, "struct PlannedTrajectory {"), 1u);
  EXPECT_LT(plan.find("struct Time {"), plan.find("struct ManeuverPrimitive {"));
  EXPECT_LT(plan.find("struct ManeuverPrimitive {"), plan.find("struct PlannedTrajectory {"));
  EXPECT_EQ(plan.find("//"), std::string::npos);
  EXPECT_EQ(plan.find("#"), std::string::npos);
  const std::string state = idl_schema("helix::VehicleState");
  EXPECT_NE(state.find("struct VehicleState {"), std::string::npos);
  EXPECT_EQ(state.find("struct PlannedTrajectory {"), std::string::npos);
}

TEST(IdlSchema, EveryCatalogTopicHasASchemaAndUnknownTypesAreNamed) {
  for (const dds::TopicInfo& t : dds::topic_catalog()) {
    const std::string name(t.type.substr(t.type.rfind(':') + 1));
    EXPECT_NE(idl_schema(t.type).find("struct " + name + " {"), std::string::npos) << t.type;
  }
  try {
    idl_schema("helix::NoSuchType");
    ADD_FAILURE() << "no error";
  } catch (const IdlSchemaError& e) {
    EXPECT_NE(std::string(e.what()).find("no idl/*.idl defines NoSuchType in module helix"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(idl_schema("px4_msgs::VehicleOdometry"), IdlSchemaError);
  EXPECT_THROW(idl_schema("foxglove::VehicleState"), IdlSchemaError);  // helix's, not Foxglove's
  const std::string poses = idl_schema("foxglove::PosesInFrame");      // idl/foxglove
  EXPECT_NE(poses.find("struct PosesInFrame {"), std::string::npos);
  EXPECT_EQ(poses.find("module helix"), std::string::npos);
}

}  // namespace
}  // namespace helix::record
