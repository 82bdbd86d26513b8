// Reading a LAMMPS deck written by `repose export lammps` (study/export/lammps_deck.cpp) in the
// tests of its 2D and 3D forms.
#pragma once

#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

namespace repose::test {

// The words of the deck's `variable NAME string "..."` line (a granular model's arguments).
inline std::vector<std::string> model_words(const std::string& input, const std::string& name) {
  const std::string tag = "variable " + name + " string \"";
  const auto at = input.find(tag);
  EXPECT_NE(at, std::string::npos) << input;
  if (at == std::string::npos) return {};
  const auto end = input.find('"', at + tag.size());
  std::istringstream s(input.substr(at + tag.size(), end - at - tag.size()));
  std::vector<std::string> words;
  for (std::string w; s >> w;) words.push_back(w);
  return words;
}

}  // namespace repose::test
