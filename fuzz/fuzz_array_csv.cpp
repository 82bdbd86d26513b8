// Fuzz target: a user's orthogonal array as CSV (read_array_csv, then the strength-2 check and the
// level signature). Refusals are std::invalid_argument.
#include <stdexcept>

#include "fuzz/fuzz_input.hpp"
#include "study/doe/orthogonal_array.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = repose::fuzz::input_file(data, size, "array.in.csv");
  try {
    const repose::study::OrthogonalArray a = repose::study::read_array_csv(path);
    std::string problem;
    (void)repose::study::has_strength_two(a, &problem);
    (void)repose::study::level_signature(a.levels);
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
