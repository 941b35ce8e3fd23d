// The one strict-YAML policy (cbm/core/strict_yaml.hpp): keys given twice, nearest-key suggestions,
// non-finite numbers, and the limits that stop a document of nested aliases or of many megabytes
// before a reader walks it.
#include <chrono>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "cbm/core/strict_yaml.hpp"
#include "cbm/error.hpp"

namespace cbm {
namespace {

std::string error_of(const std::string& text) {
  try {
    parse_strict_yaml(StrictYaml("f.yaml", nullptr), text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(StrictYaml, KeyGivenTwiceIsAnErrorWithBothLines) {
  EXPECT_EQ(error_of("a: 1\nb:\n  c: 2\n  c: 2\n"),
            "f.yaml: line 4: key 'c' given twice in one mapping (first on line 3, in 'b'); YAML keys must be unique");
  EXPECT_NE(error_of("a: [{x: 1, x: 1}]\n").find("line 1: key 'x' given twice in one mapping (first on line 1, in 'a[0]')"),
            std::string::npos);
  EXPECT_EQ(error_of("a: 1\nb: {c: 2}\n"), "");
}

TEST(StrictYaml, NestedAliasesAreRefusedQuickly) {
  // Ten levels of ten aliases: 1e10 nodes once expanded, from 400 bytes.
  std::string doc = "l0: &l0 [x, x, x, x, x, x, x, x, x, x]\n";
  for (int i = 1; i <= 9; ++i) {
    const std::string n = std::to_string(i);
    doc.append("l").append(n).append(": &l").append(n).append(" [");
    for (int j = 0; j < 10; ++j) {
      doc += j ? ", *l" : "*l";
      doc += std::to_string(i - 1);
    }
    doc += "]\n";
  }
  const auto t0 = std::chrono::steady_clock::now();
  const std::string e = error_of(doc);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_NE(e.find("more than 2000000 YAML nodes once its aliases are expanded"), std::string::npos) << e;
  EXPECT_LT(s, 20.0);  // a generous bound for a sanitizer build; about 1 s in Release
  // A few aliases of a real kind (a shared material block) pass.
  EXPECT_EQ(error_of("m: &m {E: 1, nu: 0.3}\na: *m\nb: *m\n"), "");
}

TEST(StrictYaml, TooLargeATextIsRefusedBeforeParsing) {
  const std::string big(kMaxYamlBytes + 1, ' ');
  EXPECT_NE(error_of(big).find("more than the 64 MiB a YAML input may have"), std::string::npos);
}

TEST(StrictYaml, NumbersAndTheNearestKey) {
  std::vector<std::string> warnings;
  const StrictYaml y("f.yaml", &warnings);
  const YAML::Node doc = parse_strict_yaml(y, "a: .nan\nb: abc\nc: 2.5\nlag_dampr: 1\n");
  try {
    y.number(doc["a"], "a");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "f.yaml: a: '.nan' is not a finite number (line 1)");
  }
  try {
    y.number(doc["b"], "b");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "f.yaml: b: 'abc' is not a number (line 2)");
  }
  try {
    y.integer(doc["c"], "c", 0, 10);
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "f.yaml: c: 2.5 is not a whole number");
  }
  EXPECT_EQ(nearest_key("lag_dampr", {"lag_damper", "flap_spring"}), "lag_damper");
  EXPECT_EQ(nearest_key("xyz", {"lag_damper", "flap_spring"}), "");
  KeySchema k;
  k.add("", {"a", "b", "c", "lag_damper"});
  k.check(doc, y);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_EQ(warnings[0], "f.yaml: unknown key 'lag_dampr' (line 4) (ignored; did you mean 'lag_damper'?)");
}

}  // namespace
}  // namespace cbm
