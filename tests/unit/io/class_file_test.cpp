// Vehicle classes from TOML and --set: values land where they should, and every mistake
// is reported with file:line.
#include <gtest/gtest.h>

#include "core/diag.hpp"
#include "io/class_file.hpp"

namespace psim {
namespace {

std::string error_of(const std::string& text) {
  try {
    parse_class_toml(text, "classes.toml", default_class_specs());
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ClassFile, OverridesAndAddsClasses) {
  const auto specs = parse_class_toml(R"(
[class.acc]
tau = 1.0

[class.truck]
model = "idm"
letter = "T"
length = 12.0
a_max = 0.8
)",
                                      "classes.toml", default_class_specs());
  const ClassTable t = build_class_table(specs, "paper-table");
  EXPECT_EQ(t[t.find("acc")].params.at("tau"), 1.0);
  EXPECT_EQ(t[t.find("acc")].params.at("delta1"), 8.0);  // the preset still applies
  EXPECT_EQ(t[t.find("T")].length, 12.0);
  EXPECT_EQ(kinematics(t[t.find("truck")].model).a_max, 0.8);
}

TEST(ClassFile, ErrorsNameFileAndLine) {
  EXPECT_NE(error_of("[class.acc]\ntau = \n").find("classes.toml:2"), std::string::npos);  // malformed
  const std::string typed = error_of("[class.acc]\n\ntau = \"fast\"\n");
  EXPECT_NE(typed.find("classes.toml:3"), std::string::npos) << typed;
  EXPECT_NE(typed.find("'tau' must be a number"), std::string::npos) << typed;
  const std::string typo = error_of("[class.acc]\ntua = 1.0\n");
  EXPECT_NE(typo.find("classes.toml:2"), std::string::npos) << typo;
  EXPECT_NE(typo.find("did you mean 'tau'"), std::string::npos) << typo;
  const std::string range = error_of("[class.ordinary]\na_max = -1\n");
  EXPECT_NE(range.find("classes.toml:2"), std::string::npos) << range;
  EXPECT_NE(range.find("out of range"), std::string::npos) << range;
  const std::string model = error_of("[class.x]\nmodel = \"idn\"\nletter = \"X\"\n");
  EXPECT_NE(model.find("classes.toml:2"), std::string::npos) << model;
  EXPECT_NE(model.find("did you mean 'idm'"), std::string::npos) << model;
  EXPECT_NE(error_of("[vehicles]\n").find("unknown top-level key 'vehicles'"), std::string::npos);
}

TEST(ClassFile, CommandLineOverrides) {
  auto specs = default_class_specs();
  apply_class_override(specs, "cacc.tau=0.6", "--set");
  EXPECT_EQ(build_class_table(specs, "").all()[2].params.at("tau"), 0.6);
  EXPECT_THROW(apply_class_override(specs, "cacc.tau=abc", "--set"), InputError);
  EXPECT_THROW(apply_class_override(specs, "bus.tau=1", "--set"), InputError);
  EXPECT_THROW(apply_class_override(specs, "acc.tau=-1", "--set"), InputError);
  EXPECT_THROW(apply_class_override(specs, "acc.taux=1", "--set"), InputError);
  EXPECT_THROW(apply_class_override(specs, "tau=1", "--set"), InputError);
}

}  // namespace
}  // namespace psim
