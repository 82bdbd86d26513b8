// Fuzz target: a test configuration file (load_test_config: TOML, every key, validation). The
// only acceptable failure is ConfigError; anything else escaping, a crash or a sanitizer report
// is a bug.
#include "fuzz/fuzz_input.hpp"
#include "study/aor/test_config.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = repose::fuzz::input_file(data, size, "config.toml");
  try {
    const repose::study::TestConfig c = repose::study::load_test_config(path);
    (void)repose::study::to_toml(c, "");
  } catch (const repose::study::ConfigError&) {
  }
  return 0;
}
