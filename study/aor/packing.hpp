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
//
// The loose fill (test.fill = "porosity") places a given number of disks at a lower packing
// fraction by the same algorithm, on enlarged disks (loose_deposition below).
#pragma once

#include <functional>
#include <stdexcept>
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

// Radii drawn from next_radius() until the disks' area, sum pi r^2, reaches area_m2 (the last one
// takes it over): the count of a fill at a given porosity n, area_m2 = (1 - n) x its region's area.
std::vector<double> radii_for_area(double area_m2, const std::function<double()>& next_radius);

// The porosity fill cannot place the disks at that porosity: the region is too small for them
// even dropped and rolled at their own size.
struct PorosityTooLow : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Places all the disks, without overlaps, between x_min and x_max above floor_y and below top_y,
// spread evenly over that region whatever their total area (the loose fill of a given porosity):
// the disks are dropped and rolled with their radii enlarged by a factor f >= 1 (the same drop
// positions, drawn once from uniform01), f the largest that still puts every disk below top_y
// (bisection, to 1e-4); each disk then keeps its own radius at its enlarged twin's centre, with a
// gap of (f - 1) r around it. Throws PorosityTooLow when they do not fit even at f = 1.
std::vector<DepositedDisk> loose_deposition(const std::vector<double>& radii, double x_min_m,
                                            double x_max_m, double floor_y_m, double top_y_m,
                                            const std::function<double()>& uniform01);

// The 2D porosity of the disks in the region from floor_y up to top_y between the walls: 1 - the
// area of the disks below top_y (a disk crossing top_y counts with its segment below it) over
// (x_max - x_min) (top_y - floor_y). The disks are taken to lie between the walls, above the
// floor.
double porosity_below(const std::vector<engine::Vec>& position, const std::vector<double>& radius,
                      double x_min_m, double x_max_m, double floor_y_m, double top_y_m);

}  // namespace repose::study
