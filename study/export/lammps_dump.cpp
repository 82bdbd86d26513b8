#include "study/export/lammps_dump.hpp"

#include <algorithm>
#include <array>
#include <fstream>
#include <numeric>
#include <optional>
#include <sstream>

#include "study/common/config_error.hpp"

namespace repose::study {

namespace {

// The columns the measurement needs, in this order.
constexpr std::array<const char*, 4> kColumns = {"id", "x", "y", "radius"};

class DumpReader {
 public:
  explicit DumpReader(const std::string& path) : path_(path), in_(path) {
    if (!in_) throw ConfigError(path + ": cannot open the dump file");
  }
  bool next(std::string& line) {
    if (!std::getline(in_, line)) return false;
    ++line_;
    return true;
  }
  std::string next_or_fail(const std::string& what) {
    std::string line;
    if (!next(line)) fail("the file ends before " + what);
    return line;
  }
  [[noreturn]] void fail(const std::string& message) const {
    throw ConfigError(path_ + ":" + std::to_string(line_) + ": " + message);
  }
  template <class T>
  T number(const std::string& text, const std::string& what) const {
    std::istringstream s(text);
    T value{};
    if (!(s >> value)) fail("expected " + what + ", got '" + text + "'");
    return value;
  }

 private:
  std::string path_;
  std::ifstream in_;
  std::size_t line_ = 0;
};

// Where id, x, y and radius are among the columns of an "ITEM: ATOMS ..." header.
std::array<std::size_t, 4> column_indices(const DumpReader& reader, const std::string& header) {
  std::istringstream s(header.substr(std::string("ITEM: ATOMS").size()));
  std::vector<std::string> names;
  for (std::string name; s >> name;) names.push_back(name);
  std::array<std::size_t, 4> index{};
  for (std::size_t k = 0; k < kColumns.size(); ++k) {
    const auto it = std::find(names.begin(), names.end(), kColumns[k]);
    if (it == names.end()) {
      reader.fail("the ATOMS columns lack '" + std::string(kColumns[k]) +
                  "' (the measurement needs id x y radius: dump ... custom ... id x y radius)");
    }
    index[k] = static_cast<std::size_t>(it - names.begin());
  }
  return index;
}

// The atoms of one snapshot, after its ITEM: ATOMS header.
DumpSnapshot read_atoms(DumpReader& reader, const std::string& header, std::int64_t timestep,
                        std::size_t count) {
  const std::array<std::size_t, 4> index = column_indices(reader, header);
  const std::size_t needed = *std::max_element(index.begin(), index.end()) + 1;
  DumpSnapshot unsorted;
  unsorted.timestep = timestep;
  for (std::size_t a = 0; a < count; ++a) {
    std::istringstream s(reader.next_or_fail("all " + std::to_string(count) + " atoms are listed"));
    std::vector<std::string> fields;
    for (std::string f; s >> f;) fields.push_back(f);
    if (fields.size() < needed) reader.fail("an atom line has too few columns");
    const double radius = reader.number<double>(fields[index[3]], "a radius");
    if (!(radius > 0)) reader.fail("the radius must be positive, got " + fields[index[3]]);
    unsorted.id.push_back(reader.number<std::int64_t>(fields[index[0]], "an atom id"));
    unsorted.position.emplace_back(reader.number<double>(fields[index[1]], "x"),
                                   reader.number<double>(fields[index[2]], "y"));
    unsorted.radius.push_back(radius);
  }
  std::vector<std::size_t> order(count);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(),
            [&unsorted](std::size_t a, std::size_t b) { return unsorted.id[a] < unsorted.id[b]; });
  DumpSnapshot sorted;
  sorted.timestep = timestep;
  for (std::size_t k : order) {
    sorted.id.push_back(unsorted.id[k]);
    sorted.position.push_back(unsorted.position[k]);
    sorted.radius.push_back(unsorted.radius[k]);
  }
  return sorted;
}

}  // namespace

DumpSnapshot read_last_dump_snapshot(const std::string& path) {
  DumpReader reader(path);
  std::optional<DumpSnapshot> last;
  // The current snapshot's header so far (plain values and flags: GCC 12 warns, falsely, that an
  // optional's value may be read uninitialised here).
  std::int64_t timestep = 0;
  std::size_t count = 0;
  bool have_timestep = false, have_count = false;
  for (std::string line; reader.next(line);) {
    if (line.rfind("ITEM: TIMESTEP", 0) == 0) {
      timestep = reader.number<std::int64_t>(reader.next_or_fail("the timestep"), "a timestep");
      have_timestep = true;
      have_count = false;
    } else if (line.rfind("ITEM: NUMBER OF ATOMS", 0) == 0) {
      count = reader.number<std::size_t>(reader.next_or_fail("the atom count"), "an atom count");
      have_count = true;
    } else if (line.rfind("ITEM: ATOMS", 0) == 0) {
      if (!have_timestep || !have_count) {
        reader.fail("ITEM: ATOMS before ITEM: TIMESTEP and NUMBER OF ATOMS");
      }
      last = read_atoms(reader, line, timestep, count);
      have_timestep = false;
    }
  }
  if (!last) {
    throw ConfigError(path + ": no snapshot (ITEM: ATOMS) in the file; is it a LAMMPS text dump?");
  }
  return *last;
}

}  // namespace repose::study
