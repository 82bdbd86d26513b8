// The shear test's CSV and SVG files (see shear_output.hpp).
#include "study/shear/shear_output.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "study/common/atomic_file.hpp"
#include "study/common/axis_ticks.hpp"
#include "study/common/number_text.hpp"

namespace repose::study {

namespace {

// The CSV files keep ten significant digits, as the AOR test's.
std::string ten_digits(double v) {
  return significant_digits_text(v, 10);
}

std::string csv_of(const std::vector<std::pair<std::string, std::string>>& fields) {
  std::string header, row;
  for (const auto& [name, value] : fields) {
    header += (header.empty() ? "" : ",") + name;
    row += (row.empty() ? "" : ",") + value;
  }
  return header + "\n" + row + "\n";
}

// A plot area of 640 x 400 px at (80, 50) mapping [x0, x1] x [y0, y1], with axes, round ticks
// and labels.
class Chart {
 public:
  Chart(double x0, double x1, double y0, double y1) : x0_(x0), x1_(x1), y0_(y0), y1_(y1) {}
  double X(double x) const { return 80 + (x - x0_) / (x1_ - x0_) * 640; }
  double Y(double y) const { return 450 - (y - y0_) / (y1_ - y0_) * 400; }

  std::string frame(const std::string& title, const std::string& x_label,
                    const std::string& y_label) const {
    std::ostringstream s;
    s << "<svg xmlns='http://www.w3.org/2000/svg' width='800' height='520' viewBox='0 0 800 520' "
      << "font-family='sans-serif' font-size='13'>\n<rect width='100%' height='100%' "
         "fill='white'/>\n"
      << "<rect x='80' y='50' width='640' height='400' fill='none' stroke='black'/>\n";
    const AxisTicks xt = ticks_within(x0_, x1_), yt = ticks_within(y0_, y1_);
    for (int k = 0; k < xt.count; ++k) {
      s << "<line x1='" << ten_digits(X(xt.value(k))) << "' y1='450' x2='"
        << ten_digits(X(xt.value(k))) << "' y2='454' stroke='black'/>\n<text x='"
        << ten_digits(X(xt.value(k))) << "' y='468' text-anchor='middle'>" << xt.label(k)
        << "</text>\n";
    }
    for (int k = 0; k < yt.count; ++k) {
      s << "<line x1='76' y1='" << ten_digits(Y(yt.value(k))) << "' x2='80' y2='"
        << ten_digits(Y(yt.value(k))) << "' stroke='black'/>\n<text x='74' y='"
        << ten_digits(Y(yt.value(k)) + 4) << "' text-anchor='end'>" << yt.label(k) << "</text>\n";
    }
    s << "<text x='400' y='30' text-anchor='middle' font-size='14'>" << title << "</text>\n"
      << "<text x='400' y='500' text-anchor='middle'>" << x_label << "</text>\n"
      << "<text x='18' y='250' text-anchor='middle' transform='rotate(-90 18 250)'>" << y_label
      << "</text>\n";
    return s.str();
  }

 private:
  double x0_, x1_, y0_, y1_;
};

const char* const kColours[] = {"#1f4fa8", "#d0312d", "#2a9d3a", "#8e44ad", "#e67e22", "#555555"};

std::string colour(std::size_t k) {
  return kColours[k % (sizeof kColours / sizeof kColours[0])];
}

}  // namespace

std::vector<std::pair<std::string, std::string>> shear_result_fields(const ShearResult& r,
                                                                     const TestConfig& config) {
  (void)config;
  return {{"internal_friction", ten_digits(r.internal_friction)},
          {"internal_friction_angle_deg", ten_digits(r.internal_friction_angle_deg)},
          {"cohesion_pa", ten_digits(r.cohesion_pa)},
          {"fit_r2", ten_digits(r.fit_r2)},
          {"internal_friction_se", ten_digits(r.internal_friction_se)},
          {"cohesion_se", ten_digits(r.cohesion_se)},
          {"residual_friction", ten_digits(r.residual_friction)},
          {"residual_friction_angle_deg", ten_digits(r.residual_friction_angle_deg)},
          {"residual_cohesion_pa", ten_digits(r.residual_cohesion_pa)},
          {"residual_fit_r2", ten_digits(r.residual_fit_r2)},
          {"residual_friction_se", ten_digits(r.residual_friction_se)},
          {"residual_cohesion_se", ten_digits(r.residual_cohesion_se)},
          {"normal_stresses", std::to_string(r.stresses.size())},
          {"inertial_number_max", ten_digits(r.inertial_number_max)},
          {"particles", std::to_string(r.particles)},
          {"box_width_m", ten_digits(r.box_width_m)},
          {"box_height_m", ten_digits(r.box_height_m)},
          {"time_step_s", ten_digits(r.time_step_s)},
          {"wall_time_s", ten_digits(r.wall_time_s)},
          {"seed", std::to_string(r.seed)}};
}

std::vector<std::string> shear_result_columns() {
  std::vector<std::string> names;
  for (const auto& field : shear_result_fields(ShearResult{}, TestConfig{})) {
    names.push_back(field.first);
  }
  return names;
}

std::string shear_result_csv(const ShearResult& r, const TestConfig& config) {
  return csv_of(shear_result_fields(r, config));
}

std::string stresses_csv(const ShearResult& r) {
  std::string out =
      "normal_stress_pa,measured_normal_stress_pa,peak_shear_stress_pa,residual_shear_stress_pa,"
      "peak_displacement_m,max_overlap_over_d,normal_stress_max_deviation,force_imbalance,"
      "inertial_number,consolidated,consolidation_time_s,lid_height_start_m,lid_height_end_m,"
      "particles_lost,steps\n";
  for (const ShearStressResult& s : r.stresses) {
    out += ten_digits(s.normal_stress_pa) + "," + ten_digits(s.measured_normal_stress_pa) + "," +
           ten_digits(s.peak_shear_stress_pa) + "," + ten_digits(s.residual_shear_stress_pa) + "," +
           ten_digits(s.peak_displacement_m) + "," + ten_digits(s.max_overlap_over_d) + "," +
           ten_digits(s.normal_stress_max_deviation) + "," + ten_digits(s.force_imbalance) + "," +
           ten_digits(s.inertial_number) + "," + (s.consolidated ? "1" : "0") + "," +
           ten_digits(s.consolidation_time_s) + "," + ten_digits(s.lid_height_start_m) + "," +
           ten_digits(s.lid_height_end_m) + "," + std::to_string(s.particles_lost) + "," +
           std::to_string(s.steps) + "\n";
  }
  return out;
}

std::string curves_csv(const ShearResult& r) {
  std::string out =
      "normal_stress_pa,displacement_m,shear_stress_pa,measured_normal_stress_pa,lid_height_m,"
      "lower_push_n,upper_receive_n\n";
  for (const ShearStressResult& s : r.stresses) {
    for (const ShearCurveSample& c : s.curve) {
      out += ten_digits(s.normal_stress_pa) + "," + ten_digits(c.displacement_m) + "," +
             ten_digits(c.shear_stress_pa) + "," + ten_digits(c.normal_stress_pa) + "," +
             ten_digits(c.lid_height_m) + "," + ten_digits(c.lower_push_n) + "," +
             ten_digits(c.upper_receive_n) + "\n";
    }
  }
  return out;
}

std::string shear_curves_svg(const ShearResult& r, const TestConfig& config) {
  double x1 = 1e-12, y0 = 0, y1 = 1e-12;
  for (const ShearStressResult& s : r.stresses) {
    for (const ShearCurveSample& c : s.curve) {
      x1 = std::max(x1, c.displacement_m * 1e3);
      y0 = std::min(y0, c.shear_stress_pa * 1e-3);
      y1 = std::max(y1, c.shear_stress_pa * 1e-3 * 1.1);
    }
  }
  const Chart chart(0, x1, y0, y1);
  std::ostringstream s;
  s << chart.frame("Shear stress against displacement (stress = force / (W t), t = " +
                       significant_digits_text(config.material.thickness_m, 6) + " m)",
                   "displacement of the lower half (mm)", "shear stress (kPa)");
  for (std::size_t k = 0; k < r.stresses.size(); ++k) {
    const ShearStressResult& st = r.stresses[k];
    s << "<polyline fill='none' stroke='" << colour(k) << "' stroke-width='1.5' points='";
    for (const ShearCurveSample& c : st.curve) {
      s << ten_digits(chart.X(c.displacement_m * 1e3)) << ","
        << ten_digits(chart.Y(c.shear_stress_pa * 1e-3)) << " ";
    }
    s << "'/>\n<text x='600' y='" << 70 + 18 * k << "' fill='" << colour(k)
      << "'>sigma = " << significant_digits_text(st.normal_stress_pa * 1e-3, 4) << " kPa</text>\n";
  }
  s << "</svg>\n";
  return s.str();
}

std::string mohr_coulomb_svg(const ShearResult& r, const TestConfig& config) {
  double x1 = 1e-12, y1 = 1e-12;
  for (const ShearStressResult& s : r.stresses) {
    x1 = std::max(x1, s.measured_normal_stress_pa * 1e-3 * 1.1);
    y1 = std::max(y1, s.peak_shear_stress_pa * 1e-3 * 1.2);
  }
  const double y0 = std::min({0.0, r.cohesion_pa * 1e-3, r.residual_cohesion_pa * 1e-3});
  const Chart chart(0, x1, y0, y1);
  std::ostringstream s;
  s << chart.frame("Mohr-Coulomb: peak mu_i = " + significant_digits_text(r.internal_friction, 4) +
                       " (" + significant_digits_text(r.internal_friction_angle_deg, 4) +
                       " deg), c = " + significant_digits_text(r.cohesion_pa, 4) +
                       " Pa; residual " + significant_digits_text(r.residual_friction, 4) +
                       " (t = " + significant_digits_text(config.material.thickness_m, 6) + " m)",
                   "normal stress (kPa)", "shear stress (kPa)");
  const struct {
    double slope, intercept_pa;
    const char* stroke;
  } lines[] = {{r.internal_friction, r.cohesion_pa, "#d0312d"},
               {r.residual_friction, r.residual_cohesion_pa, "#1f4fa8"}};
  for (const auto& l : lines) {
    s << "<line x1='" << ten_digits(chart.X(0)) << "' y1='"
      << ten_digits(chart.Y(l.intercept_pa * 1e-3)) << "' x2='" << ten_digits(chart.X(x1))
      << "' y2='" << ten_digits(chart.Y(l.intercept_pa * 1e-3 + l.slope * x1)) << "' stroke='"
      << l.stroke << "' stroke-width='1.5'/>\n";
  }
  for (const ShearStressResult& st : r.stresses) {
    const double x = chart.X(st.measured_normal_stress_pa * 1e-3);
    s << "<circle cx='" << ten_digits(x) << "' cy='"
      << ten_digits(chart.Y(st.peak_shear_stress_pa * 1e-3))
      << "' r='5' fill='#d0312d'/>\n<rect x='" << ten_digits(x - 4) << "' y='"
      << ten_digits(chart.Y(st.residual_shear_stress_pa * 1e-3) - 4)
      << "' width='8' height='8' fill='#1f4fa8'/>\n";
  }
  s << "<text x='100' y='75' fill='#d0312d'>peak shear stress (circles) and its fit</text>\n"
    << "<text x='100' y='93' fill='#1f4fa8'>residual shear stress (squares) and its fit</text>\n"
    << "</svg>\n";
  return s.str();
}

void write_shear_outputs(const std::string& dir, const ShearResult& result,
                         const TestConfig& config) {
  std::filesystem::create_directories(dir);
  write_file_atomically(dir + "/stresses.csv", stresses_csv(result));
  write_file_atomically(dir + "/curves.csv", curves_csv(result));
  write_file_atomically(dir + "/shear_curves.svg", shear_curves_svg(result, config));
  write_file_atomically(dir + "/mohr_coulomb.svg", mohr_coulomb_svg(result, config));
  write_file_atomically(dir + "/result.csv", shear_result_csv(result, config));
}

}  // namespace repose::study
