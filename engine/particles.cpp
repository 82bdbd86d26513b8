// Compaction of the particle arrays after deletions.
#include "engine/particles.hpp"

namespace repose::engine {

namespace {

template <class T>
void compact_array(std::vector<T>& values, const std::vector<char>& keep) {
  std::size_t out = 0;
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (keep[i]) values[out++] = values[i];
  }
  values.resize(out);
}

}  // namespace

std::vector<std::int64_t> Particles::compact(const std::vector<char>& keep) {
  std::vector<std::int64_t> new_index(size(), -1);
  std::int64_t next = 0;
  for (std::size_t i = 0; i < size(); ++i) {
    if (keep[i]) new_index[i] = next++;
  }
  compact_array(position, keep);
  compact_array(velocity, keep);
  compact_array(angle, keep);
  compact_array(angular_velocity, keep);
  compact_array(radius, keep);
  compact_array(mass, keep);
  compact_array(inertia, keep);
  compact_array(inverse_mass, keep);
  compact_array(inverse_inertia, keep);
  compact_array(id, keep);
  compact_array(force, keep);
  compact_array(torque, keep);
  compact_array(contact_force, keep);
  return new_index;
}

}  // namespace repose::engine
