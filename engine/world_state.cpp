// World checkpoints: the evolving state as bytes, and back (world.hpp, save_state).
//
// Layout: a magic line, a format number, a byte-order mark and the contact law (its
// ContactLawKind), then the fields in a fixed order, each array preceded
// by its length. Doubles are copied as stored, so a restored world continues bit for bit. A vector
// is its components (2 in the plane, 3 in space); a contact history is the law's History::kFields
// in order; the particle arrays are those of Particles::for_each_array. What the state determines
// (the per-pair constants, the thread buffers) is recomputed on restore, exactly as the last
// rebuild computed it.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <type_traits>
#include <utility>

#include "engine/world.hpp"

namespace repose::engine {

// Named, not anonymous: the members below are templates of external linkage whose lambdas
// capture these types (GCC's -Wsubobject-linkage).
namespace state_bytes {

constexpr std::string_view kMagic = "repose world state\n";
constexpr std::string_view kMagic3 = "repose world state in space\n";  // a World3's
constexpr std::uint32_t kFormat = 2;  // 2: the contact law after the byte-order mark
constexpr std::uint32_t kByteOrderMark = 0x01020304;

// A vector of the plane or of space (Eigen): written as its components.
template <class T>
constexpr bool kIsVector = std::is_base_of_v<Eigen::MatrixBase<T>, T>;

// A contact history (ContactLaw::History): written as its kFields.
template <class T>
constexpr bool kIsHistory = requires {
  T::kFields;
};

class StateWriter {
 public:
  template <class T>
  void value(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    const auto* c = reinterpret_cast<const char*>(&v);
    bytes_.append(c, sizeof(T));
  }
  template <class V>
  void vec(const V& v) {
    for (int d = 0; d < V::RowsAtCompileTime; ++d) value(v[d]);
  }
  template <class T>
  void array(const std::vector<T>& values) {
    value(static_cast<std::uint64_t>(values.size()));
    if constexpr (kIsVector<T>) {
      for (const T& v : values) vec(v);
    } else if constexpr (kIsHistory<T>) {
      for (const T& h : values) {
        for (const auto field : T::kFields) value(h.*field);
      }
    } else {
      static_assert(std::is_arithmetic_v<T>);
      bytes_.append(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(T));
    }
  }
  std::string& bytes() { return bytes_; }

 private:
  std::string bytes_;
};

class StateReader {
 public:
  explicit StateReader(std::string_view bytes) : bytes_(bytes) {}
  template <class T>
  T value() {
    static_assert(std::is_trivially_copyable_v<T>);
    T v;
    std::memcpy(&v, take(sizeof(T)), sizeof(T));
    return v;
  }
  template <class V>
  V vec() {
    V v;
    for (int d = 0; d < V::RowsAtCompileTime; ++d) v[d] = value<double>();
    return v;
  }
  // An array, its length checked against the bytes left before anything is allocated.
  template <class T>
  std::vector<T> array(const char* what) {
    const auto count = value<std::uint64_t>();
    std::size_t element = sizeof(T);
    if constexpr (kIsVector<T>) element = T::RowsAtCompileTime * sizeof(double);
    if constexpr (kIsHistory<T>) element = T::kFields.size() * sizeof(double);
    if (count > (bytes_.size() - at_) / element) fail(std::string(what) + ": truncated");
    std::vector<T> values(static_cast<std::size_t>(count));
    for (T& v : values) {
      if constexpr (kIsVector<T>) {
        v = vec<T>();
      } else if constexpr (kIsHistory<T>) {
        for (const auto field : T::kFields) v.*field = value<double>();
      } else {
        v = value<T>();
      }
    }
    return values;
  }
  void expect(std::string_view text) {
    if (bytes_.size() - at_ < text.size() || bytes_.substr(at_, text.size()) != text) {
      fail("not a Repose world state");
    }
    at_ += text.size();
  }
  bool at_end() const { return at_ == bytes_.size(); }
  [[noreturn]] static void fail(const std::string& why) { throw DefinitionError("state", why); }

 private:
  const char* take(std::size_t n) {
    if (bytes_.size() - at_ < n) fail("truncated");
    const char* p = bytes_.data() + at_;
    at_ += n;
    return p;
  }
  std::string_view bytes_;
  std::size_t at_ = 0;
};

template <class History>
void write_list(StateWriter& w, const NeighborList<History>& list) {
  w.array(list.offsets);
  w.array(list.partner);
  w.array(list.history);
}

// A list of `rows` rows whose partners are below partner_end (and, for particle pairs, above the
// row, sorted): anything else is a corrupt or foreign state.
template <class History>
NeighborList<History> read_list(StateReader& r, const char* what, std::size_t rows,
                                std::size_t partner_end, bool partners_are_particles) {
  NeighborList<History> list;
  list.offsets = r.array<std::uint32_t>(what);
  list.partner = r.array<std::uint32_t>(what);
  list.history = r.array<History>(what);
  const std::string name(what);
  if (list.offsets.size() != rows + 1 || list.offsets.front() != 0 ||
      list.offsets.back() != list.partner.size() || list.history.size() != list.partner.size()) {
    StateReader::fail(name + ": rows do not match the particles");
  }
  // Rising offsets, ending at the entry count: every row lies within the entries.
  if (!std::is_sorted(list.offsets.begin(), list.offsets.end())) {
    StateReader::fail(name + ": rows out of order");
  }
  for (std::size_t i = 0; i < rows; ++i) {
    for (std::uint32_t e = list.offsets[i]; e < list.offsets[i + 1]; ++e) {
      const std::uint32_t j = list.partner[e];
      const bool sorted = e == list.offsets[i] || list.partner[e - 1] < j;
      if (j >= partner_end || !sorted || (partners_are_particles && j <= i)) {
        StateReader::fail(name + ": a partner out of range");
      }
    }
  }
  return list;
}

// The particle arrays (Particles::for_each_array), checked: all of one length, and no value that
// no world can hold (a damaged file), which is refused rather than stepped.
template <class P>
P read_particles(StateReader& r) {
  P p;
  p.for_each_array([&r](const char* name, auto& values) {
    values = r.array<typename std::decay_t<decltype(values)>::value_type>(name);
  });
  const std::size_t n = p.position.size();
  std::as_const(p).for_each_array([n](const char*, const auto& values) {
    if (values.size() != n) StateReader::fail("particle arrays of different lengths");
  });
  for (std::size_t i = 0; i < n; ++i) {
    const bool finite = p.position[i].allFinite() && p.velocity[i].allFinite() &&
                        all_finite(p.angle[i]) && all_finite(p.angular_velocity[i]) &&
                        p.force[i].allFinite() && all_finite(p.torque[i]);
    const bool positive = p.radius[i] > 0 && p.mass[i] > 0 && p.inertia[i] > 0 &&
                          p.inverse_mass[i] > 0 && p.inverse_inertia[i] > 0 &&
                          std::isfinite(p.radius[i]) && std::isfinite(p.inverse_mass[i]) &&
                          std::isfinite(p.inverse_inertia[i]);
    if (!finite || !positive) {
      StateReader::fail("particle " + std::to_string(i) +
                        " has a non-finite or non-positive value");
    }
  }
  return p;
}

// The walls' evolving state into copies of the world's walls (which the definition made): in the
// plane the end points and velocity; in space the origin and velocity, with the shape, axis and
// size that must be the definition's.
template <class Space, class Wall>
std::vector<Wall> read_walls(StateReader& r, std::vector<Wall> walls) {
  using Vec = typename Space::Vec;
  if (r.value<std::uint64_t>() != walls.size()) {
    StateReader::fail("saved with another number of walls: another definition");
  }
  for (Wall& wall : walls) {
    if constexpr (Space::kDimension == 2) {
      wall.a = r.vec<Vec>();
      wall.b = r.vec<Vec>();
      wall.velocity = r.vec<Vec>();
      if (!wall.a.allFinite() || !wall.b.allFinite() || !wall.velocity.allFinite() ||
          wall.a == wall.b) {
        StateReader::fail("wall '" + wall.name + "' has non-finite or coincident end points");
      }
    } else {
      wall.origin = r.vec<Vec>();
      const auto shape = r.value<std::uint32_t>();
      const Vec axis = r.vec<Vec>();
      const auto radius = r.value<double>();
      const auto length = r.value<double>();
      wall.velocity = r.vec<Vec>();
      if (shape != static_cast<std::uint32_t>(wall.shape) || axis != wall.axis ||
          std::memcmp(&radius, &wall.radius, sizeof radius) != 0 ||
          std::memcmp(&length, &wall.length, sizeof length) != 0) {
        StateReader::fail("wall '" + wall.name +
                          "' was saved with another shape, axis or size: another definition");
      }
      if (!wall.origin.allFinite() || !wall.velocity.allFinite()) {
        StateReader::fail("wall '" + wall.name + "' has a non-finite position or velocity");
      }
    }
  }
  return walls;
}

}  // namespace state_bytes

using namespace state_bytes;

template <ContactLaw L>
std::string BasicWorld<L>::save_state() const {
  StateWriter w;
  w.bytes().append(Space::kDimension == 2 ? kMagic : kMagic3);
  w.value(kFormat);
  w.value(kByteOrderMark);
  w.value(static_cast<std::uint32_t>(L::kKind));
  w.value(dt_);
  w.value(time_);
  w.value(steps_);
  p_.for_each_array([&w](const char*, const auto& values) { w.array(values); });
  w.value(static_cast<std::uint64_t>(walls_.size()));
  for (const Wall& wall : walls_) {
    if constexpr (Space::kDimension == 2) {
      w.vec(wall.a);
      w.vec(wall.b);
    } else {
      // The geometry too, so that a world of other walls refuses the state.
      w.vec(wall.origin);
      w.value(static_cast<std::uint32_t>(wall.shape));
      w.vec(wall.axis);
      w.value(wall.radius);
      w.value(wall.length);
    }
    w.vec(wall.velocity);
  }
  w.array(wall_force_);
  w.value(search_.rebuild_count());
  w.array(search_.reference_position());
  w.array(search_.reference_wall_a());
  write_list(w, pairs_);
  write_list(w, wall_pairs_);
  return std::move(w.bytes());
}

template <ContactLaw L>
void BasicWorld<L>::restore_state(std::string_view bytes) {
  StateReader r(bytes);
  r.expect(Space::kDimension == 2 ? kMagic : kMagic3);
  if (r.value<std::uint32_t>() != kFormat) StateReader::fail("another format version");
  if (r.value<std::uint32_t>() != kByteOrderMark) StateReader::fail("another byte order");
  const auto law = r.value<std::uint32_t>();
  if (law != static_cast<std::uint32_t>(L::kKind)) {
    const bool known = law <= static_cast<std::uint32_t>(ContactLawKind::hertz_mindlin);
    StateReader::fail(std::string("saved by a world of the ") +
                      (known ? to_string(static_cast<ContactLawKind>(law)) : "unknown") +
                      " contact law, this world's is " + to_string(L::kKind) +
                      ": another definition");
  }
  const auto dt = r.value<double>();
  if (std::memcmp(&dt, &dt_, sizeof dt) != 0) {
    StateReader::fail("saved with a time step of " + std::to_string(dt) + " s, this world steps " +
                      std::to_string(dt_) + " s: another definition");
  }
  const auto time = r.value<double>();
  const auto steps = r.value<std::int64_t>();
  Particles p = read_particles<Particles>(r);
  const std::size_t n = p.position.size();
  std::vector<Wall> walls = read_walls<Space>(r, walls_);
  std::vector<Vec> wall_force = r.array<Vec>("wall force");
  const auto rebuilds = r.value<std::int64_t>();
  std::vector<Vec> reference = r.array<Vec>("reference position");
  std::vector<Vec> reference_wall = r.array<Vec>("reference wall position");
  using History = typename L::History;
  List pairs = read_list<History>(r, "pair list", n, n, true);
  List wall_pairs = read_list<History>(r, "wall list", n, walls.size(), false);
  if (wall_force.size() != walls.size() || reference.size() != n ||
      reference_wall.size() != walls.size()) {
    StateReader::fail("the rebuild reference does not match the particles and walls");
  }
  if (!r.at_end()) StateReader::fail("bytes after the end of the state");

  // Everything read and checked: only now is this world changed.
  time_ = time;
  steps_ = steps;
  p_ = std::move(p);
  walls_ = std::move(walls);
  wall_force_ = std::move(wall_force);
  search_.restore(std::move(reference), std::move(reference_wall), rebuilds);
  pairs_ = std::move(pairs);
  wall_pairs_ = std::move(wall_pairs);
  refresh_pair_constants();  // and the thread buffers, as at the rebuild that made these lists
}

template std::string BasicWorld<LinearRollingVdw>::save_state() const;
template void BasicWorld<LinearRollingVdw>::restore_state(std::string_view bytes);
template std::string BasicWorld<HertzMindlin>::save_state() const;
template void BasicWorld<HertzMindlin>::restore_state(std::string_view bytes);
template std::string BasicWorld<LinearRollingVdw3>::save_state() const;
template void BasicWorld<LinearRollingVdw3>::restore_state(std::string_view bytes);

}  // namespace repose::engine
