// Fast generation of a dense packing without overlaps: sequential "drop and roll" deposition
// (Visscher and Bolsterli's algorithm).
//
// Each disk is dropped at a random x; when it lands on a disk it rolls down that disk's surface
// until it touches a second support (another disk, a side wall or the floor). It stays where the
// two supports hold it from both sides; otherwise it rolls on over the new support, or falls off
// when it passes the equator of the one it rolls on. Every disk ends resting on two supports and
// nothing overlaps: the result is a gravitationally stable packing (packing fraction about 0.8
// for polydisperse disks) built by geometry alone, not by a simulated pour, which a short settle
// then brings into force equilibrium. Disks are placed in the order given.
#pragma once

#include <functional>
#include <vector>

#include "engine/space.hpp"

namespace repose::study {

struct DepositedDisk {
  engine::Vec position;  // m
  double radius_m;
};

// Deposits disks with the given radii between side walls at x_min and x_max onto a floor at
// floor_y, each until its top would pass top_y (the rest are not placed). uniform01() supplies the
// random drop positions (values in [0, 1)).
std::vector<DepositedDisk> drop_and_roll_deposition(const std::vector<double>& radii,
                                                    double x_min_m, double x_max_m,
                                                    double floor_y_m, double top_y_m,
                                                    const std::function<double()>& uniform01);

}  // namespace repose::study
