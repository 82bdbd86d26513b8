// Fuzz targets' common part: the parsers read files, so each input is written to a file in a
// per-process scratch directory first (which also holds the files a design may refer to).
#pragma once

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>

namespace repose::fuzz {

// The scratch directory: tiny_base.toml (a base configuration) and array.csv (a user array) are
// there for designs to name. Removed when the process ends normally (a crash keeps it, with the
// input that crashed).
inline const std::filesystem::path& scratch() {
  struct Scratch {
    std::filesystem::path path =
        std::filesystem::temp_directory_path() / ("repose_fuzz_" + std::to_string(::getpid()));
    Scratch() {
      std::filesystem::create_directories(path);
      std::filesystem::copy_file(REPOSE_SOURCE_DIR "/tests/data/tiny_base.toml",
                                 path / "tiny_base.toml",
                                 std::filesystem::copy_options::overwrite_existing);
      std::ofstream(path / "array.csv") << "A,B,C\n1,1,1\n1,2,2\n2,1,2\n2,2,1\n";
    }
    ~Scratch() {
      std::error_code ignored;  // nothing to report at exit
      std::filesystem::remove_all(path, ignored);
    }
  };
  static const Scratch scratch;
  return scratch.path;
}

// Writes the input to scratch()/name and returns the path.
inline std::string input_file(const std::uint8_t* data, std::size_t size, const char* name) {
  const std::filesystem::path path = scratch() / name;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path.string();
}

}  // namespace repose::fuzz
