#include "study/aor/aor_output.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "study/common/atomic_file.hpp"
#include "study/common/number_text.hpp"

namespace repose::study {

namespace {

// runs.csv, the contour CSV, the heap SVG and the VTK frames keep ten significant digits.
std::string ten_digits(double v) {
  return significant_digits_text(v, 10);
}

// Text for an SVG element: the markup characters escaped.
std::string xml_text(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '<')
      out += "&lt;";
    else if (c == '>')
      out += "&gt;";
    else if (c == '&')
      out += "&amp;";
    else
      out += c;
  }
  return out;
}

}  // namespace

std::vector<std::pair<std::string, std::string>> heap_fields(const HeapMeasurement& h) {
  return {{"aor_mean_deg", ten_digits(h.aor_mean_deg)},
          {"aor_left_deg", ten_digits(h.left.angle_deg)},
          {"aor_right_deg", ten_digits(h.right.angle_deg)},
          {"fit_r2", ten_digits(std::min(h.left.r2, h.right.r2))},
          {"fit_r2_left", ten_digits(h.left.r2)},
          {"fit_r2_right", ten_digits(h.right.r2)},
          {"heap", to_string(h.shape)},
          {"fit_residual_left_m", ten_digits(h.left.residual_m)},
          {"fit_residual_right_m", ten_digits(h.right.residual_m)},
          {"heap_height_m", ten_digits(h.heap_height_m)},
          {"fixed_base_angle_deg", ten_digits(h.fixed_base_angle_deg)}};
}

std::vector<std::pair<std::string, std::string>> result_fields(const AorResult& r,
                                                               const TestConfig& config) {
  std::vector<std::pair<std::string, std::string>> fields = heap_fields(r.heap);
  const std::vector<std::pair<std::string, std::string>> run = {
      {"particles_generated", std::to_string(r.particles_generated)},
      {"particles_retained", std::to_string(r.particles_retained)},
      {"porosity_generated", ten_digits(r.porosity_generated)},
      {"porosity_settled", ten_digits(r.porosity_settled)},
      {"wall_mass_end_of_lift_kg", ten_digits(r.wall_mass_end_of_lift_kg)},
      {"wall_mass_kg", ten_digits(r.wall_mass_kg)},
      {"wall_particles", std::to_string(r.wall_particles)},
      {"steps", std::to_string(r.steps)},
      {"simulated_time_s", ten_digits(r.simulated_time_s)},
      {"wall_time_s", ten_digits(r.wall_time_s)},
      {"seed", std::to_string(r.seed)},
      {"time_step_s", ten_digits(r.time_step_s)},
      {"mass_model", engine::to_string(config.material.mass_model)},
      {"psd_kind", to_string(config.psd.kind)},
      {"psd_number_mean_m", ten_digits(r.sampled.number_mean_m)},
      {"psd_d10_m", ten_digits(r.sampled.d10_m)},
      {"psd_d50_m", ten_digits(r.sampled.d50_m)},
      {"psd_d90_m", ten_digits(r.sampled.d90_m)},
      {"settled", r.settled ? "1" : "0"},
      {"lifted", r.lifted ? "1" : "0"},
      {"at_rest", r.at_rest ? "1" : "0"},
      {"settle_time_s", ten_digits(r.settle_time_s)},
      {"lift_time_s", ten_digits(r.lift_time_s)},
      {"rest_time_s", ten_digits(r.rest_time_s)}};
  fields.insert(fields.end(), run.begin(), run.end());
  return fields;
}

std::vector<std::pair<std::string, std::string>> space_fields(const AorResult& r) {
  std::vector<std::pair<std::string, std::string>> fields;
  if (r.dimensions != 3) return fields;
  for (const DirectionProfile& d : r.directions) {
    char azimuth[16];
    std::snprintf(azimuth, sizeof azimuth, "%03d", static_cast<int>(std::lround(d.azimuth_deg)));
    const std::string name = std::string("aor_az") + azimuth;
    fields.push_back({name + "_deg", ten_digits(d.heap.aor_mean_deg)});
    fields.push_back({name + "_left_deg", ten_digits(d.heap.left.angle_deg)});
    fields.push_back({name + "_right_deg", ten_digits(d.heap.right.angle_deg)});
  }
  fields.push_back({"cone_aor_deg", r.cone.ok ? ten_digits(r.cone.angle_deg) : "nan"});
  fields.push_back({"cone_fit_r2", r.cone.ok ? ten_digits(r.cone.r2) : "nan"});
  fields.push_back({"cone_apex_height_m", r.cone.ok ? ten_digits(r.cone.apex_height_m) : "nan"});
  fields.push_back({"cone_points", std::to_string(r.cone.points)});
  return fields;
}

std::vector<std::string> result_columns() {
  std::vector<std::string> names;
  for (const auto& field : result_fields(AorResult{}, TestConfig{})) names.push_back(field.first);
  return names;
}

std::string result_csv(const AorResult& r, const TestConfig& config) {
  std::string header, row;
  std::vector<std::pair<std::string, std::string>> fields = result_fields(r, config);
  const std::vector<std::pair<std::string, std::string>> space = space_fields(r);
  fields.insert(fields.end(), space.begin(), space.end());
  for (const auto& [name, value] : fields) {
    header += (header.empty() ? "" : ",") + name;
    row += (row.empty() ? "" : ",") + value;
  }
  return header + "\n" + row + "\n";
}

std::string profile_csv(const HeapMeasurement& heap, const std::string& failure) {
  std::string out = failure.empty() ? "" : "# failed run: " + failure + "\n";
  out += "x_m,height_m,occupied\n";
  for (const ContourColumn& c : heap.contour) {
    out += ten_digits(c.x_m) + "," + ten_digits(c.height_m) + "," + (c.occupied ? "1" : "0") + "\n";
  }
  return out;
}

std::string profile_csv(const AorResult& r, const std::string& failure) {
  if (r.dimensions != 3) return profile_csv(r.heap, failure);
  std::string out = failure.empty() ? "" : "# failed run: " + failure + "\n";
  out += "direction_deg,x_m,height_m,occupied\n";
  for (const DirectionProfile& d : r.directions) {
    for (const ContourColumn& c : d.heap.contour) {
      out += ten_digits(d.azimuth_deg) + "," + ten_digits(c.x_m) + "," + ten_digits(c.height_m) +
             "," + (c.occupied ? "1" : "0") + "\n";
    }
  }
  return out;
}

namespace {

// The picture's frame: scene coordinates (m, y up) to pixels (y down), spanning the plate and the
// heap with margins.
struct PileFrame {
  double half_plate_m, top_m, px_per_m, width_px, height_px;
  PileFrame(const AorResult& r, const TestConfig& config)
      : half_plate_m(0.5 * config.test.plate_width_m),
        top_m(std::max(r.heap.heap_height_m * 1.4, 0.25 * config.test.plate_width_m)),
        px_per_m(900.0 / (2 * half_plate_m)),
        width_px(900 + 40),
        height_px(top_m * px_per_m + 120) {}
  double x(double x_m) const { return 20 + (x_m + half_plate_m) * px_per_m; }
  double y(double y_m) const { return height_px - 60 - y_m * px_per_m; }
};

// The particles below the frame's top: in 2D every disk; in 3D the spheres of the first
// direction's section (its columns' width about the plane through the axis at azimuth 0, the x-z
// plane), as the contour there saw them.
void write_pile_particles(std::ostringstream& s, const PileFrame& f, const AorResult& r) {
  s << "<g fill='#c9b48a' stroke='#7a6a48' stroke-width='0.3'>\n";
  auto circle = [&](double x, double y, double radius) {
    if (y > f.top_m) return;
    s << "<circle cx='" << ten_digits(f.x(x)) << "' cy='" << ten_digits(f.y(y)) << "' r='"
      << ten_digits(radius * f.px_per_m) << "'/>\n";
  };
  for (std::size_t i = 0; i < r.position.size(); ++i) {
    circle(r.position[i].x(), r.position[i].y(), r.radius[i]);
  }
  const std::vector<ContourColumn>& first = r.heap.contour;
  const double section = first.size() > 1 ? 0.5 * (first[1].x_m - first[0].x_m) : 0.0;
  for (std::size_t i = 0; i < r.position3.size(); ++i) {
    if (std::abs(r.position3[i].y()) <= section) {
      circle(r.position3[i].x(), r.position3[i].z(), r.radius[i]);
    }
  }
  s << "</g>\n";
}

// The contour and the flank fits of each direction (in 3D, one colour per direction).
void write_pile_profiles(std::ostringstream& s, const PileFrame& f, const AorResult& r) {
  static const char* const kContourColours[] = {"#1f4fa8", "#2a9d3c", "#8e3fb0", "#d08a1f"};
  static const char* const kFitColours[] = {"#d0312d", "#e0701b", "#b0306e", "#7a4a2a"};
  std::vector<const HeapMeasurement*> profiles;
  if (r.dimensions == 3) {
    for (const DirectionProfile& d : r.directions) profiles.push_back(&d.heap);
  } else {
    profiles.push_back(&r.heap);
  }
  for (std::size_t k = 0; k < profiles.size(); ++k) {
    s << "<polyline fill='none' stroke='" << kContourColours[k % 4]
      << "' stroke-width='1.5' points='";
    for (const ContourColumn& c : profiles[k]->contour)
      s << ten_digits(f.x(c.x_m)) << "," << ten_digits(f.y(c.height_m)) << " ";
    s << "'/>\n";
    for (const FlankFit* fit : {&profiles[k]->left, &profiles[k]->right}) {
      if (!fit->ok) continue;
      const double x0 = fit->x_from_m, x1 = fit->x_to_m;
      s << "<line x1='" << ten_digits(f.x(x0)) << "' y1='"
        << ten_digits(f.y(fit->intercept_m + fit->slope * x0)) << "' x2='" << ten_digits(f.x(x1))
        << "' y2='" << ten_digits(f.y(fit->intercept_m + fit->slope * x1)) << "' stroke='"
        << kFitColours[k % 4] << "' stroke-width='2.5'/>\n";
    }
  }
}

// The result line at the top (or the failure, in red) and the legend at the bottom.
void write_pile_captions(std::ostringstream& s, const PileFrame& f, const AorResult& r,
                         const TestConfig& config, const std::string& failure) {
  char text[256];
  std::snprintf(text, sizeof text,
                "AOR %.2f deg (left %.2f, right %.2f; fit r2 %.3f / %.3f); heap %.3f mm; "
                "atan(2h/L) %.2f deg; %zu particles",
                r.heap.aor_mean_deg, r.heap.left.angle_deg, r.heap.right.angle_deg, r.heap.left.r2,
                r.heap.right.r2, r.heap.heap_height_m * 1e3, r.heap.fixed_base_angle_deg,
                r.particles_retained);
  if (failure.empty()) {
    s << "<text x='20' y='30' font-family='sans-serif' font-size='14'>" << text
      << (r.heap.shape == HeapShape::flat ? "; flat heap (flanks fitted to every column)" : "")
      << "</text>\n";
  } else {
    s << "<text x='20' y='30' font-family='sans-serif' font-size='14' fill='#d0312d'>"
      << "FAILED run, no result: " << xml_text(failure) << "</text>\n";
  }
  s << "<text x='20' y='" << ten_digits(f.height_px - 25)
    << "' font-family='sans-serif' font-size='13'>"
    << (r.dimensions == 3 ? "3D: round plate " : "plate ")
    << ten_digits(config.test.plate_width_m * 1e3);
  if (r.dimensions == 3) {
    s << " mm; contours (blue, green, purple, ...) and flank fits (red, orange, ...) of the "
         "directions at";
    for (const DirectionProfile& d : r.directions) s << " " << ten_digits(d.azimuth_deg);
    s << " deg; spheres of the 0 deg section";
    if (r.cone.ok) s << "; cone fitted to the surface " << ten_digits(r.cone.angle_deg) << " deg";
    s << "; fits between ";
  } else {
    s << " mm; contour (blue), flank fits (red) between ";
  }
  s << ten_digits(config.measure.fit_low * 100) << " % and "
    << ten_digits(config.measure.fit_high * 100) << " % of the heap height</text>\n";
}

}  // namespace

std::string pile_svg(const AorResult& r, const TestConfig& config, const std::string& failure) {
  const PileFrame f(r, config);
  std::ostringstream s;
  s << "<svg xmlns='http://www.w3.org/2000/svg' width='" << ten_digits(f.width_px) << "' height='"
    << ten_digits(f.height_px) << "' viewBox='0 0 " << ten_digits(f.width_px) << " "
    << ten_digits(f.height_px) << "'>\n"
    << "<rect width='100%' height='100%' fill='white'/>\n"
    << "<line x1='" << ten_digits(f.x(-f.half_plate_m)) << "' y1='" << ten_digits(f.y(0))
    << "' x2='" << ten_digits(f.x(f.half_plate_m)) << "' y2='" << ten_digits(f.y(0))
    << "' stroke='black' stroke-width='3'/>\n";
  write_pile_particles(s, f, r);
  write_pile_profiles(s, f, r);
  write_pile_captions(s, f, r, config, failure);
  s << "</svg>\n";
  return s.str();
}

VtkSeries::VtkSeries(std::string directory, std::int64_t resumed_at_step)
    : directory_(std::move(directory)) {
  std::filesystem::create_directories(directory_);
  if (resumed_at_step < 0) return;
  last_step_ = resumed_at_step;  // that frame, if it is one, was written before
  std::ifstream in(directory_ + "/series.pvd");
  std::string line;
  while (std::getline(in, line)) {
    // <DataSet timestep='T' file='frame_SSSSSSSS.vtp'/>, as write_frame writes it.
    double t = 0;
    long long step = 0;
    if (std::sscanf(line.c_str(), "<DataSet timestep='%lf' file='frame_%lld.vtp'/>", &t, &step) ==
            2 &&
        step <= resumed_at_step) {
      char name[64];
      std::snprintf(name, sizeof name, "frame_%08lld.vtp", step);
      frames_.emplace_back(t, name);
    }
  }
}

void VtkSeries::write_frame(const engine::World& world) {
  write(world.particles(), world.time_s(), world.step_count());
}

void VtkSeries::write_frame(const engine::World3& world) {
  write(world.particles(), world.time_s(), world.step_count());
}

template <class P>
void VtkSeries::write(const P& p, double time_s, std::int64_t step) {
  if (last_step_ == step) return;  // already written
  last_step_ = step;
  // A vector's three components, z = 0 in the plane.
  auto xyz = [](const auto& v) {
    return ten_digits(v.x()) + " " + ten_digits(v.y()) + " " +
           (v.size() == 3 ? ten_digits(v[v.size() - 1]) : std::string("0"));
  };
  std::ostringstream s;
  s << "<?xml version='1.0'?>\n<VTKFile type='PolyData' version='0.1' byte_order='LittleEndian'>\n"
    << "<PolyData><Piece NumberOfPoints='" << p.size() << "' NumberOfVerts='" << p.size()
    << "' NumberOfLines='0'"
    << " NumberOfStrips='0' NumberOfPolys='0'>\n<Points><DataArray type='Float64' "
    << "NumberOfComponents='3' format='ascii'>\n";
  for (std::size_t i = 0; i < p.size(); ++i) {
    s << xyz(p.position[i]) << "\n";
  }
  // One vertex cell per particle, so that ParaView draws them without a filter.
  s << "</DataArray></Points>\n<Verts><DataArray type='Int64' Name='connectivity' "
    << "format='ascii'>\n";
  for (std::size_t i = 0; i < p.size(); ++i) s << i << "\n";
  s << "</DataArray>\n<DataArray type='Int64' Name='offsets' format='ascii'>\n";
  for (std::size_t i = 0; i < p.size(); ++i) s << i + 1 << "\n";
  s << "</DataArray></Verts>\n<PointData Scalars='radius'>\n"
    << "<DataArray type='Float64' Name='radius' format='ascii'>\n";
  for (std::size_t i = 0; i < p.size(); ++i) s << ten_digits(p.radius[i]) << "\n";
  s << "</DataArray>\n<DataArray type='Float64' Name='velocity' NumberOfComponents='3' "
    << "format='ascii'>\n";
  for (std::size_t i = 0; i < p.size(); ++i) {
    s << xyz(p.velocity[i]) << "\n";
  }
  s << "</DataArray>\n<DataArray type='UInt32' Name='id' format='ascii'>\n";
  for (std::size_t i = 0; i < p.size(); ++i) s << p.id[i] << "\n";
  s << "</DataArray>\n</PointData>\n</Piece></PolyData>\n</VTKFile>\n";
  char name[64];
  std::snprintf(name, sizeof name, "frame_%08lld.vtp", static_cast<long long>(step));
  write_file_atomically(directory_ + "/" + name, s.str());
  frames_.emplace_back(time_s, name);
  std::ostringstream pvd;
  pvd << "<?xml version='1.0'?>\n<VTKFile type='Collection' version='0.1'>\n<Collection>\n";
  for (const auto& [t, file] : frames_) {
    pvd << "<DataSet timestep='" << ten_digits(t) << "' file='" << file << "'/>\n";
  }
  pvd << "</Collection>\n</VTKFile>\n";
  write_file_atomically(directory_ + "/series.pvd", pvd.str());
}

}  // namespace repose::study
