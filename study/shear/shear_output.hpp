// The outputs of a shear test: stresses.csv (one row per normal stress), result.csv (the fits, one
// row), curves.csv (the sampled curves), shear_curves.svg (shear stress against displacement,
// like the paper's Figure 6a) and mohr_coulomb.svg (the fits, like Figure 6b).
#pragma once

#include <string>

#include "study/shear/shear_test.hpp"

namespace repose::study {

std::string stresses_csv(const ShearResult& result);
std::string shear_result_csv(const ShearResult& result, const TestConfig& config);
std::string curves_csv(const ShearResult& result);
std::string shear_curves_svg(const ShearResult& result, const TestConfig& config);
std::string mohr_coulomb_svg(const ShearResult& result, const TestConfig& config);

// Writes the five files into dir (created if needed), each atomically.
void write_shear_outputs(const std::string& dir, const ShearResult& result,
                         const TestConfig& config);

}  // namespace repose::study
