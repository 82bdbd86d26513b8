// Hashed cell grid and Verlet-list maintenance (see neighbor_list.hpp).
#include "engine/neighbor_list.hpp"

#include <algorithm>
#include <cmath>

namespace repose::engine {

void NeighborList::clear(std::size_t row_count) {
  offsets.assign(row_count + 1, 0);
  partner.clear();
  history.clear();
}

void NeighborList::remap(const std::vector<std::int64_t>& new_index, std::size_t new_count,
                         bool partners_are_particles) {
  NeighborList out;
  out.offsets.assign(new_count + 1, 0);
  out.partner.reserve(partner.size());
  out.history.reserve(history.size());
  std::size_t row = 0;
  for (std::size_t i = 0; i < rows(); ++i) {
    if (new_index[i] < 0) continue;
    for (std::uint32_t e = offsets[i]; e < offsets[i + 1]; ++e) {
      std::uint32_t p = partner[e];
      if (partners_are_particles) {
        if (new_index[p] < 0) continue;
        p = static_cast<std::uint32_t>(new_index[p]);
      }
      out.partner.push_back(p);
      out.history.push_back(history[e]);
    }
    out.offsets[++row] = static_cast<std::uint32_t>(out.partner.size());
  }
  *this = std::move(out);
}

void NeighborList::permute(const std::vector<std::uint32_t>& new_index,
                           bool partners_are_particles) {
  struct Entry {
    std::uint32_t row, partner;
    ContactHistory history;
  };
  std::vector<Entry> entries;
  entries.reserve(partner.size());
  for (std::size_t i = 0; i < rows(); ++i) {
    for (std::uint32_t e = offsets[i]; e < offsets[i + 1]; ++e) {
      Entry x{new_index[i], partner[e], history[e]};
      if (partners_are_particles) {
        x.partner = new_index[partner[e]];
        if (x.partner < x.row) {
          std::swap(x.partner, x.row);
          x.history = swapped_bodies(x.history);
        }
      }
      entries.push_back(x);
    }
  }
  std::sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) {
    return a.row != b.row ? a.row < b.row : a.partner < b.partner;
  });
  const std::size_t n = rows();
  offsets.assign(n + 1, 0);
  partner.clear();
  history.clear();
  for (const Entry& x : entries) {
    ++offsets[x.row + 1];
    partner.push_back(x.partner);
    history.push_back(x.history);
  }
  for (std::size_t i = 0; i < n; ++i) offsets[i + 1] += offsets[i];
}

namespace {

// The grid cell of a coordinate u (m, from the grid's origin) for cells of side cell_m, clamped
// to +-2^62 cells so that neither the conversion nor the neighbouring cells' indices overflow. A
// particle clamped into an edge cell (one 1e300 m away, or not a number) is still tested by
// distance against the particles it shares cells with, so no pair is missed or invented.
std::int64_t cell_index(double u, double cell_m) {
  constexpr double kLimit = 4611686018427387904.0;  // 2^62
  const double c = std::floor(u / cell_m);
  return static_cast<std::int64_t>(c < kLimit ? (c > -kLimit ? c : -kLimit) : kLimit);
}

std::size_t bucket_of(std::int64_t cx, std::int64_t cy, std::size_t mask) {
  const auto h = static_cast<std::uint64_t>(cx) * 0x9E3779B97F4A7C15ull ^
                 static_cast<std::uint64_t>(cy) * 0xC2B2AE3D27D4EB4Full;
  return static_cast<std::size_t>(h >> 17) & mask;
}

// Appends row i's new entries (sorted partners in `found`) to `list`, taking the history of
// entries that row i of `previous` already had.
void append_row(std::size_t i, const std::vector<std::uint32_t>& found,
                const NeighborList& previous, NeighborList& list) {
  std::uint32_t old = 0, old_end = 0;
  if (i < previous.rows()) {
    old = previous.offsets[i];
    old_end = previous.offsets[i + 1];
  }
  for (std::uint32_t p : found) {
    while (old < old_end && previous.partner[old] < p) ++old;
    const bool kept = old < old_end && previous.partner[old] == p;
    list.partner.push_back(p);
    list.history.push_back(kept ? previous.history[old] : ContactHistory{});
  }
  list.offsets.push_back(static_cast<std::uint32_t>(list.partner.size()));
}

}  // namespace

void NeighborSearch::rebuild(const std::vector<Vec>& position, const std::vector<double>& radius,
                             const std::vector<Wall>& walls, NeighborList& pairs,
                             NeighborList& wall_pairs) {
  build_pairs(position, radius, pairs);
  build_wall_pairs(position, radius, walls, wall_pairs);
  reference_position_ = position;
  reference_wall_a_.clear();
  for (const Wall& w : walls) reference_wall_a_.push_back(w.a);
  ++rebuilds_;
}

void NeighborSearch::build_pairs(const std::vector<Vec>& position,
                                 const std::vector<double>& radius, NeighborList& pairs) {
  const std::size_t n = position.size();
  std::swap(previous_, pairs);
  pairs.offsets.assign(1, 0);
  pairs.partner.clear();
  pairs.history.clear();
  if (n == 0) return;

  const double r_max = *std::max_element(radius.begin(), radius.end());
  const double cell = 2.0 * r_max + reach_m_ + skin_m_;
  Vec origin = position[0];
  for (const Vec& p : position) origin = origin.cwiseMin(p);

  std::size_t buckets = 16;
  while (buckets < 2 * n) buckets *= 2;
  const std::size_t mask = buckets - 1;
  cell_x_.resize(n);
  cell_y_.resize(n);
  bucket_start_.assign(buckets + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    cell_x_[i] = cell_index(position[i].x() - origin.x(), cell);
    cell_y_[i] = cell_index(position[i].y() - origin.y(), cell);
    ++bucket_start_[bucket_of(cell_x_[i], cell_y_[i], mask) + 1];
  }
  for (std::size_t b = 0; b < buckets; ++b) bucket_start_[b + 1] += bucket_start_[b];
  bucket_particles_.resize(n);
  {
    std::vector<std::uint32_t> fill(bucket_start_.begin(), bucket_start_.end() - 1);
    for (std::size_t i = 0; i < n; ++i) {
      bucket_particles_[fill[bucket_of(cell_x_[i], cell_y_[i], mask)]++] =
          static_cast<std::uint32_t>(i);
    }
  }

  const double extra = reach_m_ + skin_m_;
  for (std::size_t i = 0; i < n; ++i) {
    candidates_.clear();
    for (std::int64_t dx = -1; dx <= 1; ++dx) {
      for (std::int64_t dy = -1; dy <= 1; ++dy) {
        const std::int64_t cx = cell_x_[i] + dx, cy = cell_y_[i] + dy;
        const std::size_t b = bucket_of(cx, cy, mask);
        for (std::uint32_t s = bucket_start_[b]; s < bucket_start_[b + 1]; ++s) {
          const std::uint32_t j = bucket_particles_[s];
          // j > i lists each pair once; the cell test skips other cells sharing the bucket.
          if (j <= i || cell_x_[j] != cx || cell_y_[j] != cy) continue;
          const double range = radius[i] + radius[j] + extra;
          if ((position[j] - position[i]).squaredNorm() < range * range) candidates_.push_back(j);
        }
      }
    }
    std::sort(candidates_.begin(), candidates_.end());
    append_row(i, candidates_, previous_, pairs);
  }
}

void NeighborSearch::build_wall_pairs(const std::vector<Vec>& position,
                                      const std::vector<double>& radius,
                                      const std::vector<Wall>& walls, NeighborList& wall_pairs) {
  std::swap(previous_, wall_pairs);
  wall_pairs.offsets.assign(1, 0);
  wall_pairs.partner.clear();
  wall_pairs.history.clear();
  const double extra = reach_m_ + skin_m_;
  for (std::size_t i = 0; i < position.size(); ++i) {
    candidates_.clear();
    for (std::size_t w = 0; w < walls.size(); ++w) {
      const double range = radius[i] + extra;
      if ((position[i] - walls[w].closest_point(position[i])).squaredNorm() < range * range) {
        candidates_.push_back(static_cast<std::uint32_t>(w));
      }
    }
    append_row(i, candidates_, previous_, wall_pairs);
  }
}

bool NeighborSearch::needs_rebuild(double max_particle_move_sq,
                                   const std::vector<Wall>& walls) const {
  if (reference_wall_a_.size() != walls.size()) return true;
  const double max_particle = std::sqrt(max_particle_move_sq);
  double max_wall = 0;
  for (std::size_t w = 0; w < walls.size(); ++w) {
    max_wall = std::max(max_wall, (walls[w].a - reference_wall_a_[w]).norm());
  }
  return 2.0 * max_particle > skin_m_ || max_particle + max_wall > skin_m_;
}

void NeighborSearch::remap(const std::vector<std::int64_t>& new_index, std::size_t new_count) {
  std::vector<Vec> kept(new_count);
  for (std::size_t i = 0; i < new_index.size() && i < reference_position_.size(); ++i) {
    if (new_index[i] >= 0) kept[static_cast<std::size_t>(new_index[i])] = reference_position_[i];
  }
  reference_position_ = std::move(kept);
}

}  // namespace repose::engine
