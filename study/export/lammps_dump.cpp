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

// The columns the measurement needs, in this order: of disks (2D) and of spheres (3D).
constexpr std::array<const char*, 5> kColumns2 = {"id", "x", "y", "radius", ""};
constexpr std::array<const char*, 5> kColumns3 = {"id", "x", "y", "radius", "z"};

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
  [[noreturn]] void fail(const std::string& message) const { fail_at(line_, message); }
  [[noreturn]] void fail_at(std::size_t line, const std::string& message) const {
    throw ConfigError(path_ + ":" + std::to_string(line) + ": " + message);
  }
  std::size_t line() const { return line_; }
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

// A column the header does not have.
constexpr std::size_t kNoColumn = static_cast<std::size_t>(-1);

// Where id, x, y, radius and z are among the columns of an "ITEM: ATOMS ..." header; a 2D dump's
// z is kNoColumn where it has none.
std::array<std::size_t, 5> column_indices(const DumpReader& reader, const std::string& header,
                                          bool space) {
  std::istringstream s(header.substr(std::string("ITEM: ATOMS").size()));
  std::vector<std::string> names;
  for (std::string name; s >> name;) names.push_back(name);
  const std::array<const char*, 5>& columns = space ? kColumns3 : kColumns2;
  std::array<std::size_t, 5> index{};
  if (!space) {  // z, if the dump has it, to tell a dump of spheres
    const auto z = std::find(names.begin(), names.end(), "z");
    index[4] = z == names.end() ? kNoColumn : static_cast<std::size_t>(z - names.begin());
  }
  for (std::size_t k = 0; k < columns.size(); ++k) {
    if (*columns[k] == '\0') continue;
    const auto it = std::find(names.begin(), names.end(), columns[k]);
    if (it == names.end()) {
      reader.fail("the ATOMS columns lack '" + std::string(columns[k]) +
                  (space ? "' (the measurement of spheres needs id x y z radius: dump ... custom "
                           "... id x y z radius)"
                         : "' (the measurement needs id x y radius: dump ... custom ... id x y "
                           "radius)"));
    }
    index[k] = static_cast<std::size_t>(it - names.begin());
  }
  return index;
}

// The atoms of one snapshot, after its ITEM: ATOMS header.
DumpSnapshot read_atoms(DumpReader& reader, const std::string& header, std::int64_t timestep,
                        std::size_t count, bool space) {
  const std::size_t header_line = reader.line();
  const std::array<std::size_t, 5> index = column_indices(reader, header, space);
  std::size_t needed = 0;
  for (std::size_t i : index) {
    if (i != kNoColumn) needed = std::max(needed, i + 1);
  }
  bool all_z_zero = true;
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
    const double x = reader.number<double>(fields[index[1]], "x");
    const double y = reader.number<double>(fields[index[2]], "y");
    const double z = index[4] == kNoColumn ? 0.0 : reader.number<double>(fields[index[4]], "z");
    if (space) {
      unsorted.position3.emplace_back(x, y, z);
      all_z_zero = all_z_zero && z == 0;
    } else {
      if (z != 0) {
        reader.fail("z = " + fields[index[4]] +
                    ": a dump of spheres in space; measure it with a configuration of "
                    "test.dimensions = 3");
      }
      unsorted.position.emplace_back(x, y);
    }
    unsorted.radius.push_back(radius);
  }
  if (space && all_z_zero && count > 1) {
    reader.fail_at(header_line,
                   "every atom of this snapshot lies at z = 0: a dump of disks in the plane; "
                   "measure it with a configuration of test.dimensions = 2");
  }
  std::vector<std::size_t> order(count);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(),
            [&unsorted](std::size_t a, std::size_t b) { return unsorted.id[a] < unsorted.id[b]; });
  DumpSnapshot sorted;
  sorted.timestep = timestep;
  for (std::size_t k : order) {
    sorted.id.push_back(unsorted.id[k]);
    if (space) {
      sorted.position3.push_back(unsorted.position3[k]);
    } else {
      sorted.position.push_back(unsorted.position[k]);
    }
    sorted.radius.push_back(unsorted.radius[k]);
  }
  return sorted;
}

}  // namespace

DumpSnapshot read_last_dump_snapshot(const std::string& path, int dimensions) {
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
      last = read_atoms(reader, line, timestep, count, dimensions == 3);
      have_timestep = false;
    }
  }
  if (!last) {
    throw ConfigError(path + ": no snapshot (ITEM: ATOMS) in the file; is it a LAMMPS text dump?");
  }
  return *last;
}

}  // namespace repose::study
