#include "study/aor/packing.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <stdexcept>

namespace repose::study {

namespace {

using engine::Vec;
constexpr double kPi = std::numbers::pi;

// Columns of width 2 r_max index the disks placed so far, so that a search near x looks only at
// the columns it can reach.
class ColumnIndex {
 public:
  ColumnIndex(double x_min, double x_max, double r_max)
      : x_min_(x_min),
        width_(2 * r_max),
        columns_(static_cast<std::size_t>(std::max(1.0, std::ceil((x_max - x_min) / width_)))) {}
  void add(double x, std::size_t index) { columns_[column(x)].push_back(index); }
  template <class F>
  void for_each_near(double x_from, double x_to, F f) const {
    for (std::size_t c = column(x_from); c <= column(x_to); ++c) {
      for (std::size_t k : columns_[c]) f(k);
    }
  }

 private:
  std::size_t column(double x) const {
    const double c = std::floor((x - x_min_) / width_);
    return static_cast<std::size_t>(std::clamp(c, 0.0, static_cast<double>(columns_.size() - 1)));
  }
  double x_min_, width_;
  std::vector<std::vector<std::size_t>> columns_;
};

// Angular distance from `from` to `to` moving in direction `sign` (+1 counter-clockwise), in
// [0, 2 pi).
double sweep(double from, double to, double sign) {
  double d = sign * (to - from);
  while (d < 0) d += 2 * kPi;
  while (d >= 2 * kPi) d -= 2 * kPi;
  return d;
}

// Where a disk rolling over its support stops moving along the support's circle: it falls off
// past the support's equator, or meets another disk, a side wall or the floor.
struct RollStop {
  enum Kind { fall_off, on_disk, on_wall, on_floor } kind = fall_off;
  Vec centre;             // where the rolling disk's centre ends up
  std::size_t other = 0;  // the disk met (on_disk)
};

// The deposit being built: the disks placed so far and the box they lie in.
class Deposit {
 public:
  Deposit(double x_min, double x_max, double floor_y, double r_max, std::size_t capacity)
      : x_min_(x_min),
        x_max_(x_max),
        floor_y_(floor_y),
        r_max_(r_max),
        index_(x_min, x_max, r_max) {
    disks_.reserve(capacity);
  }

  // Drops a disk of radius r from above x, lets it fall and roll until it is held (by two disks,
  // a disk and a wall or the floor, or the floor alone), and places it unless its top would pass
  // top_y or it was not held within 10,000 moves.
  void drop(double r, double x, double top_y) {
    Vec c(x, std::numeric_limits<double>::max());
    // support: the disk being rolled on, or none while falling.
    std::optional<std::size_t> support, fell_from;
    bool placed = false;
    for (int move = 0; move < 10000 && !placed; ++move) {
      if (!support) {
        support = fall(c, r, fell_from);
        placed = !support;  // on the floor
        continue;
      }
      const RollStop stop = roll(c, r, *support);
      c = stop.centre;
      if (stop.kind == RollStop::fall_off) {
        fell_from = support;  // free fall from beside the support's equator
        support.reset();
      } else if (stop.kind == RollStop::on_disk) {
        const double xk = disks_[*support].position.x(), xj = disks_[stop.other].position.x();
        if (c.x() >= std::min(xk, xj) && c.x() <= std::max(xk, xj)) {
          placed = true;  // held from both sides
        } else {
          support = stop.other;  // roll on over the new support
        }
      } else {
        placed = true;  // a wall or the floor holds it against the support
      }
    }
    if (!placed || c.y() + r > top_y) return;
    // A hair outward, so that rounding leaves no overlap.
    c.y() += 1e-9 * r;
    if (overlaps_a_neighbour(c, r)) return;
    disks_.push_back({c, r});
    index_.add(c.x(), disks_.size() - 1);
  }

  std::vector<DepositedDisk> take() { return std::move(disks_); }

 private:
  // Falls straight down from c.y onto the highest disk below (not fell_from), or the floor: sets
  // c.y and returns the disk landed on, none on the floor.
  std::optional<std::size_t> fall(Vec& c, double r, std::optional<std::size_t> fell_from) const {
    double land = floor_y_ + r;
    std::optional<std::size_t> hit;
    index_.for_each_near(c.x() - r - r_max_, c.x() + r + r_max_, [&](std::size_t k) {
      if (fell_from && k == *fell_from) return;
      const double reach = r + disks_[k].radius_m;
      const double dx = c.x() - disks_[k].position.x();
      if (std::abs(dx) >= reach) return;
      const double y = disks_[k].position.y() + std::sqrt(reach * reach - dx * dx);
      if (y > land && y <= c.y()) {
        land = y;
        hit = k;
      }
    });
    c.y() = land;
    return hit;
  }

  // Rolls the disk at c over the support k, downhill, along the circle of radius r + r_k about
  // its centre, to the first thing it meets or the support's equator.
  RollStop roll(Vec c, double r, std::size_t support) const {
    const Vec centre = disks_[support].position;
    const double arm = r + disks_[support].radius_m;
    const double start = std::atan2(c.y() - centre.y(), c.x() - centre.x());
    const double sign = c.x() < centre.x() ? +1.0 : -1.0;  // left: counter-clockwise
    const double end = sign > 0 ? kPi : 0.0;               // the support's equator
    double best = sweep(start, end, sign);
    RollStop stop;
    // Angles below the rounding of the positions are the contacts the disk already has: the
    // angle of c - centre is known to ~eps |x| / arm, which far from the origin (a box 0.67 m
    // wide) exceeds a fixed 1e-12 rad.
    const double tiny = std::max(1e-12, 64 * std::numeric_limits<double>::epsilon() *
                                            (std::abs(centre.x()) + std::abs(centre.y())) / arm);
    auto consider = [&](double angle, RollStop::Kind kind, std::size_t k) {
      const double s = sweep(start, angle, sign);
      if (s > tiny && s < best) {
        best = s;
        stop.kind = kind;
        stop.other = k;
      }
    };
    index_.for_each_near(
        centre.x() - arm - r - r_max_, centre.x() + arm + r + r_max_, [&](std::size_t j) {
          if (j == support) return;
          const Vec to = disks_[j].position - centre;
          const double d = to.norm(), reach = r + disks_[j].radius_m;
          if (d >= arm + reach || d <= std::abs(arm - reach)) return;
          const double phi = std::atan2(to.y(), to.x());
          const double alpha =
              std::acos(std::clamp((arm * arm + d * d - reach * reach) / (2 * arm * d), -1.0, 1.0));
          consider(phi + alpha, RollStop::on_disk, j);
          consider(phi - alpha, RollStop::on_disk, j);
        });
    const double wall_x = sign > 0 ? x_min_ + r : x_max_ - r;
    const double cos_wall = (wall_x - centre.x()) / arm;
    if (std::abs(cos_wall) <= 1) consider(std::acos(cos_wall), RollStop::on_wall, 0);
    const double sin_floor = (floor_y_ + r - centre.y()) / arm;
    if (std::abs(sin_floor) <= 1) {
      consider(sign > 0 ? kPi - std::asin(sin_floor) : std::asin(sin_floor), RollStop::on_floor, 0);
    }
    const double angle = start + sign * best;
    stop.centre = centre + arm * Vec(std::cos(angle), std::sin(angle));
    return stop;
  }

  // A last check against the neighbours: rounding can still fool the rolling geometry in rare
  // cases (with 1e6 disks in a box 0.67 m wide, 3 disks; 984 before the tolerance above scaled
  // with the coordinates). Such a disk is not placed, so that the packing keeps its promise.
  bool overlaps_a_neighbour(Vec c, double r) const {
    bool overlaps = false;
    index_.for_each_near(c.x() - r - r_max_, c.x() + r + r_max_, [&](std::size_t k) {
      const double reach = r + disks_[k].radius_m;
      if ((disks_[k].position - c).squaredNorm() < reach * reach * (1 - 1e-9)) overlaps = true;
    });
    return overlaps;
  }

  double x_min_, x_max_, floor_y_, r_max_;
  ColumnIndex index_;
  std::vector<DepositedDisk> disks_;
};

}  // namespace

std::vector<DepositedDisk> drop_and_roll_deposition(const std::vector<double>& radii, double x_min,
                                                    double x_max, double floor_y, double top_y,
                                                    const std::function<double()>& uniform01) {
  if (radii.empty()) return {};
  const double r_max = *std::max_element(radii.begin(), radii.end());
  if (x_max - x_min < 2 * r_max) {
    throw std::invalid_argument("deposition: the gap is narrower than the largest disk");
  }
  Deposit deposit(x_min, x_max, floor_y, r_max, radii.size());
  for (double r : radii) deposit.drop(r, x_min + r + (x_max - x_min - 2 * r) * uniform01(), top_y);
  return deposit.take();
}

std::vector<double> radii_for_area(double area_m2, const std::function<double()>& next_radius) {
  std::vector<double> radii;
  for (double area = 0; area < area_m2;) {
    radii.push_back(next_radius());
    area += kPi * radii.back() * radii.back();
  }
  return radii;
}

std::vector<DepositedDisk> loose_deposition(const std::vector<double>& radii, double x_min,
                                            double x_max, double floor_y, double top_y,
                                            const std::function<double()>& uniform01) {
  std::vector<double> drop_at(radii.size());
  for (double& u : drop_at) u = uniform01();
  // The disks dropped and rolled at f times their radii, all of them placed, or none.
  auto deposit_enlarged = [&](double f) -> std::optional<std::vector<DepositedDisk>> {
    std::vector<double> enlarged(radii.size());
    for (std::size_t i = 0; i < radii.size(); ++i) enlarged[i] = f * radii[i];
    std::size_t next = 0;
    std::vector<DepositedDisk> d = drop_and_roll_deposition(enlarged, x_min, x_max, floor_y, top_y,
                                                            [&] { return drop_at[next++]; });
    if (d.size() != radii.size()) return std::nullopt;
    for (std::size_t i = 0; i < d.size(); ++i) d[i].radius_m = radii[i];
    return d;
  };
  std::optional<std::vector<DepositedDisk>> best = deposit_enlarged(1.0);
  if (!best) {
    throw PorosityTooLow("dropped and rolled at their own size, " + std::to_string(radii.size()) +
                         " disks do not fit below the top");
  }
  // Enlarged so much that their area exceeds the region's, they cannot fit.
  double area = 0;
  for (double r : radii) area += kPi * r * r;
  double lo = 1.0, hi = std::sqrt((x_max - x_min) * (top_y - floor_y) / area);
  while (hi - lo > 1e-4 * lo) {
    const double f = 0.5 * (lo + hi);
    if (std::optional<std::vector<DepositedDisk>> d = deposit_enlarged(f)) {
      best = std::move(d);
      lo = f;
    } else {
      hi = f;
    }
  }
  return std::move(*best);
}

double porosity_below(const std::vector<engine::Vec>& position, const std::vector<double>& radius,
                      double x_min, double x_max, double floor_y, double top_y) {
  double solid = 0;
  for (std::size_t i = 0; i < position.size(); ++i) {
    const double r = radius[i], h = std::clamp(top_y - position[i].y(), -r, r);
    // The disk's area below the line at height h above its centre (a circular segment).
    solid += r * r * std::acos(-h / r) + h * std::sqrt(r * r - h * h);
  }
  return 1 - solid / ((x_max - x_min) * (top_y - floor_y));
}

}  // namespace repose::study
