// The tests a study or a calibration can run on each job: the angle-of-repose test
// (study/aor/aor_test.hpp) and the direct shear test (study/shear/shear_test.hpp). A design names
// its test with [study] test = "aor" (the default) or "shear"; the test decides the result
// columns of runs.csv and which responses a study can analyse.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace repose::study {

enum class TestKind { aor, shear };

const char* to_string(TestKind test);  // "aor", "shear"
// The test of that name, or none.
std::optional<TestKind> test_named(const std::string& name);
// The names, for messages: "aor or shear".
std::string test_names();

// The columns of the test's result.csv, in order.
std::vector<std::string> test_result_columns(TestKind test);
// Its main response, the default of a design: aor_mean_deg, internal_friction.
std::string default_response(TestKind test);

}  // namespace repose::study
