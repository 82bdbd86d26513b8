// Fast generation of a packing without overlaps: ballistic deposition.
//
// Each disk is dropped at a random x and comes to rest on the first disk (or the floor) it would
// touch falling straight down. Every disk touches one that is already there, nothing overlaps, and
// the cost is that of a geometric search, not of a simulated pour: a short settle then turns the
// loose deposit into a packing. Disks are placed in the order given.
#pragma once

#include <functional>
#include <vector>

#include "engine/space.hpp"

namespace repose::study {

struct DepositedDisk {
  engine::Vec position;  // m
  double radius_m;
};

// Drops disks with the given radii between walls at x_min and x_max onto a floor at floor_y.
// uniform01() supplies the random x positions (values in [0, 1)).
std::vector<DepositedDisk> ballistic_deposition(const std::vector<double>& radii, double x_min_m,
                                                double x_max_m, double floor_y_m,
                                                const std::function<double()>& uniform01);

}  // namespace repose::study
