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

template <class T>
void permute_array(std::vector<T>& values, const std::vector<std::uint32_t>& order,
                   std::vector<T>& scratch) {
  scratch.resize(values.size());
  for (std::size_t k = 0; k < order.size(); ++k) scratch[k] = values[order[k]];
  values.swap(scratch);
}

template <class T>
void permute_array(std::vector<T>& values, const std::vector<std::uint32_t>& order) {
  std::vector<T> scratch;
  permute_array(values, order, scratch);
}

}  // namespace

void Particles::permute(const std::vector<std::uint32_t>& order) {
  permute_array(position, order);
  permute_array(velocity, order);
  permute_array(angle, order);
  permute_array(angular_velocity, order);
  permute_array(radius, order);
  permute_array(mass, order);
  permute_array(inertia, order);
  permute_array(inverse_mass, order);
  permute_array(inverse_inertia, order);
  permute_array(id, order);
  permute_array(force, order);
  permute_array(torque, order);
  permute_array(contact_force, order);
}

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
