#include "study/runner/test_kind.hpp"

#include "study/aor/aor_output.hpp"
#include "study/shear/shear_test.hpp"

namespace repose::study {

const char* to_string(TestKind test) {
  switch (test) {
    case TestKind::aor:
      return "aor";
    case TestKind::shear:
      return "shear";
  }
  return "?";
}

std::optional<TestKind> test_named(const std::string& name) {
  for (TestKind t : {TestKind::aor, TestKind::shear}) {
    if (name == to_string(t)) return t;
  }
  return std::nullopt;
}

std::string test_names() {
  return "aor or shear";
}

std::vector<std::string> test_result_columns(TestKind test) {
  return test == TestKind::shear ? shear_result_columns() : result_columns();
}

std::string default_response(TestKind test) {
  return test == TestKind::shear ? "internal_friction" : "aor_mean_deg";
}

}  // namespace repose::study
