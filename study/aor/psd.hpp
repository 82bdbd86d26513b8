// Particle size distributions: what a test samples its disk diameters from.
//
// Every kind is restricted to [min, max] (the classes of the paper's Table 6 are such ranges).
// A distribution is given on a number basis (the fraction of particles) or on a volume basis (the
// fraction of volume, as a laser-diffraction report gives); volume is that of spheres of the same
// diameter (d^3), the convention of such reports. Sampling uses GSL's Mersenne Twister and GSL's
// distributions, so the same seed gives the same particles with any compiler and standard library.
#pragma once

#include <gsl/gsl_rng.h>

#include <memory>
#include <string>
#include <vector>

namespace repose::study {

enum class PsdKind { uniform, gaussian, lognormal, rosin_rammler, table };
enum class PsdBasis { number, volume };

const char* to_string(PsdKind kind);
const char* to_string(PsdBasis basis);

struct PsdDef {
  PsdKind kind = PsdKind::uniform;
  PsdBasis basis = PsdBasis::number;  // default: volume for table and rosin_rammler, else number
  bool basis_given = false;
  double min_m = 20e-6;
  double max_m = 100e-6;
  // gaussian: mean (default the centre of [min, max]) and sigma (default (max - min) / 6).
  double mean_m = 0;
  double sigma_m = 0;
  // lognormal: median (default sqrt(min max)) and geometric standard deviation (default 1.5).
  double median_m = 0;
  double geometric_sd = 0;
  // rosin_rammler: Q(d) = 1 - exp(-(d / d63)^n); d63 default the centre, spread n default 3.
  double d63_m = 0;
  double spread = 0;
  // table: diameters (m, increasing) and the cumulative percentage below each (0..100).
  std::vector<double> table_diameter_m;
  std::vector<double> table_cumulative_percent;

  PsdBasis effective_basis() const;
  // Throws std::invalid_argument with the key ("psd.min", ...) as the message's first word.
  void validate() const;
};

struct PsdSummary {
  std::size_t count = 0;
  double number_mean_m = 0;
  double d10_m = 0, d50_m = 0, d90_m = 0;  // by volume (d^3)
  bool operator==(const PsdSummary&) const = default;
};

// Summary of a sample of diameters.
PsdSummary summarize(const std::vector<double>& diameters_m);
// The target's number mean and volume D10/D50/D90, computed from the distribution itself.
PsdSummary target_summary(const PsdDef& def);

class PsdSampler {
 public:
  PsdSampler(const PsdDef& def, unsigned long seed);
  ~PsdSampler();
  PsdSampler(const PsdSampler&) = delete;
  PsdSampler& operator=(const PsdSampler&) = delete;

  double next_diameter_m();
  double uniform01();  // from the same stream, for positions
  // The number density of diameters on [min, max] (unnormalised), the basis converted.
  double number_density(double diameter_m) const;

 private:
  double draw_on_own_basis();  // a diameter drawn from the kind, on its own basis
  double density_on_own_basis(double diameter_m) const;

  PsdDef def_;
  gsl_rng* rng_;
};

}  // namespace repose::study
