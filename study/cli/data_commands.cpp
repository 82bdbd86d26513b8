// repose measure (statistics of measured data, the angle of a LAMMPS heap) and repose design (the
// orthogonal-array catalogue).
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>

#include "study/aor/aor_output.hpp"
#include "study/cli/commands.hpp"
#include "study/cli/test_command.hpp"
#include "study/common/atomic_file.hpp"
#include "study/doe/orthogonal_array.hpp"
#include "study/export/dump_measurement.hpp"
#include "study/export/lammps_dump.hpp"
#include "study/stats/measurements.hpp"

namespace repose::cli {

using namespace repose::study;

namespace {

// A reader's refusal of the data (std::invalid_argument) is bad input.
int refusing_bad_data(const std::function<int()>& run) {
  try {
    return run();
  } catch (const std::invalid_argument& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitBadInput;
  }
}

int run_measure_aor(const std::vector<double>& values, const std::string& file) {
  std::vector<double> v = values;
  if (!file.empty()) {
    for (const std::vector<double>& row : read_number_rows(file))
      v.insert(v.end(), row.begin(), row.end());
  }
  if (v.size() < 2) {
    std::cerr << "error: give two or more readings: repose measure aor 36.1 35.3 35.3 ... or "
                 "--file FILE\n";
    return kExitBadInput;
  }
  const SampleStats s = sample_stats(v);
  std::printf(
      "n = %zu readings\nmean = %.4f deg\nsd = %.4f deg (n - 1)\nstandard error = %.4f deg\n95 %% "
      "interval of the mean = [%.4f, %.4f] deg (+- %.4f, t with %zu df)\n",
      s.n, s.mean, s.sd, s.se, s.mean - s.half_width, s.mean + s.half_width, s.half_width, s.n - 1);
  return kExitOk;
}

struct DumpRequest {
  std::string dump, config_path, out_dir;
  std::vector<std::string> sets;
};

// DIR/result.csv (the heap's columns of repose aor's, in 3D with each direction's and the cone's,
// and the dump's particle count and timestep), profile.csv and pile.svg of a measured dump.
void write_dump_outputs(const DumpRequest& request, const TestConfig& config,
                        const DumpSnapshot& snapshot, const AorResult& pile) {
  const std::string& dir = request.out_dir;
  std::filesystem::create_directories(dir);
  std::string header, row;
  std::vector<std::pair<std::string, std::string>> fields = heap_fields(pile.heap);
  for (auto& field : space_fields(pile)) fields.push_back(std::move(field));
  fields.emplace_back("dump_particles", std::to_string(snapshot.id.size()));
  fields.emplace_back("dump_timestep", std::to_string(snapshot.timestep));
  for (const auto& [name, value] : fields) {
    header += (header.empty() ? "" : ",") + name;
    row += (row.empty() ? "" : ",") + value;
  }
  write_file_atomically(dir + "/result.csv", header + "\n" + row + "\n");
  write_file_atomically(dir + "/profile.csv", profile_csv(pile));
  write_file_atomically(dir + "/pile.svg", pile_svg(pile, config));
  std::printf("wrote %s/result.csv, profile.csv, pile.svg\n", dir.c_str());
}

// The angle of the heap in a LAMMPS dump, by Repose's method with the configuration's plate and
// measure.* settings (and its test.dimensions: disks in the x-y plane, or spheres with z up). The
// dump has no contacts: every particle is measured (without van der Waals nothing is carried by
// the walls).
int run_measure_dump(const DumpRequest& request) {
  const TestConfig config = command_line_config(request.config_path, request.sets, std::nullopt);
  const bool space = config.test.dimensions == 3;
  const DumpSnapshot snapshot = read_last_dump_snapshot(request.dump, config.test.dimensions);
  const AorResult pile = measure_dump_snapshot(config, snapshot);
  const HeapMeasurement& heap = pile.heap;
  if (!heap.ok) {
    std::cerr << "error: " << request.dump << ": the heap could not be measured: " << heap.problem
              << "\n";
    return kExitRunFailed;
  }
  std::printf(
      "AOR %.2f deg (left %.2f, right %.2f; fit r2 %.3f / %.3f); heap height %.3f mm; "
      "fixed-base atan(2h/L) %.2f deg\n%zu %s in %s (timestep %lld), %zu on the plate "
      "measured\n",
      heap.aor_mean_deg, heap.left.angle_deg, heap.right.angle_deg, heap.left.r2, heap.right.r2,
      heap.heap_height_m * 1e3, heap.fixed_base_angle_deg, snapshot.id.size(),
      space ? "spheres" : "disks", request.dump.c_str(), static_cast<long long>(snapshot.timestep),
      heap.particles);
  if (space) print_directions_and_cone(pile.directions, pile.cone);
  if (heap.shape == HeapShape::flat) {
    std::printf(
        "the heap is flat: its flanks hold too few contour points between the fit bounds, so "
        "each is fitted to all its columns (heap = flat)\n");
  }
  if (!request.out_dir.empty()) write_dump_outputs(request, config, snapshot, pile);
  return kExitOk;
}

// "NORMAL,SHEAR" of --pair, or none.
std::optional<std::pair<double, double>> parse_pair(const std::string& p) {
  const auto comma = p.find(',');
  if (comma == std::string::npos) return std::nullopt;
  const std::string a = p.substr(0, comma), b = p.substr(comma + 1);
  char* end1 = nullptr;
  char* end2 = nullptr;
  const double s = std::strtod(a.c_str(), &end1), t = std::strtod(b.c_str(), &end2);
  if (end1 == a.c_str() || *end1 || end2 == b.c_str() || *end2) return std::nullopt;
  return std::pair{s, t};
}

int run_measure_shear(const std::vector<std::string>& pairs, const std::string& file) {
  std::vector<std::pair<double, double>> data;
  for (const std::string& p : pairs) {
    const std::optional<std::pair<double, double>> pair = parse_pair(p);
    if (!pair) {
      std::cerr << "error: --pair takes NORMAL,SHEAR (two numbers), got '" << p << "'\n";
      return kExitBadInput;
    }
    data.push_back(*pair);
  }
  if (!file.empty()) {
    for (const std::vector<double>& row : read_number_rows(file)) {
      if (row.size() != 2) {
        std::cerr << "error: " << file
                  << ": each line needs two numbers (normal stress, shear "
                     "stress)\n";
        return kExitBadInput;
      }
      data.emplace_back(row[0], row[1]);
    }
  }
  const ShearFit f = fit_shear(data);
  std::printf(
      "n = %zu (normal, shear) pairs; least-squares line tau = mu sigma + c (paper eq. 2)\nmu "
      "(internal friction coefficient) = %.4f +- %.4f (standard error)\nangle of internal "
      "friction = atan(mu) = %.2f +- %.2f deg\nc (intercept, the unit of the stresses) = %.4g +- "
      "%.3g\nr2 = %.5f\n",
      f.n, f.mu, f.mu_se, f.angle_deg, f.angle_se_deg, f.cohesion, f.cohesion_se, f.r2);
  return kExitOk;
}

void print_array(const OrthogonalArray& a) {
  std::printf("%s: %zu runs, %zu columns\nrun", a.name.c_str(), a.runs(), a.columns());
  for (std::size_t c = 0; c < a.columns(); ++c) std::printf(" %3zu", c + 1);
  std::printf("\n");
  for (std::size_t r = 0; r < a.runs(); ++r) {
    std::printf("%3zu", r + 1);
    for (int v : a.rows[r]) std::printf(" %3d", v);
    std::printf("\n");
  }
}

int print_catalogue() {
  for (const std::string& name : catalogue_names()) {
    const OrthogonalArray a = catalogue_array(name);
    std::printf("%-16s %3zu runs, %2zu columns\n", name.c_str(), a.runs(), a.columns());
  }
  std::printf(
      "also: \"full_factorial\" (any level counts), \"auto\" (the smallest array "
      "that holds the factors), or a CSV file of levels\n");
  return kExitOk;
}

}  // namespace

std::vector<Command> add_measure_commands(CLI::App& app) {
  CLI::App* measure = app.add_subcommand("measure", "Statistics of measured data");
  measure->require_subcommand(1);
  CLI::App* aor = measure->add_subcommand(
      "aor",
      "Mean, sd and 95 % interval of repeated AOR readings (deg); or, with --dump, the angle of "
      "a LAMMPS heap by Repose's method (in 3D its cone in measure.directions planes)");
  auto readings = std::make_shared<std::vector<double>>();
  auto readings_file = std::make_shared<std::string>();
  auto dump = std::make_shared<DumpRequest>();
  aor->add_option("readings", *readings, "readings in degrees, e.g. 36.1 35.3 35.3");
  CLI::Option* file_option = aor->add_option(
      "--file", *readings_file, "a file of readings (spaces, commas or lines; # comments)");
  CLI::Option* dump_option = aor->add_option(
      "--dump", dump->dump,
      "a LAMMPS text dump (its last snapshot; columns id x y radius in any order, and z when "
      "--config is a 3D test), e.g. the final.dump of a deck of repose export lammps");
  dump_option->excludes(file_option);
  aor->add_option("--config", dump->config_path,
                  "with --dump: the test configuration of the plate and measure.* keys (the "
                  "export's config.toml; default: the defaults)")
      ->needs(dump_option);
  aor->add_option("--set", dump->sets, "with --dump: override a key (repeatable)")
      ->needs(dump_option)
      ->allow_extra_args(false);
  aor->add_option("--out", dump->out_dir,
                  "with --dump: write DIR/result.csv (the heap's columns), profile.csv, pile.svg")
      ->needs(dump_option);
  CLI::App* shear = measure->add_subcommand(
      "shear", "Fit tau = mu sigma + c to direct shear data: internal friction and its angle");
  auto pairs = std::make_shared<std::vector<std::string>>();
  auto shear_file = std::make_shared<std::string>();
  shear->add_option("--pair", *pairs,
                    "NORMAL,SHEAR stresses of one test in one unit, e.g. --pair 100,52 "
                    "(repeatable)");
  shear->add_option("--file", *shear_file,
                    "a file with two numbers per line: normal stress, shear stress");
  return {{aor,
           [=] {
             if (!dump->dump.empty()) {
               if (!readings->empty()) {
                 std::cerr << "error: give readings or --dump FILE, not both\n";
                 return kExitBadInput;
               }
               return run_measure_dump(*dump);
             }
             return refusing_bad_data([&] { return run_measure_aor(*readings, *readings_file); });
           }},
          {shear, [=] {
             return refusing_bad_data([&] { return run_measure_shear(*pairs, *shear_file); });
           }}};
}

std::vector<Command> add_design_commands(CLI::App& app) {
  CLI::App* design = app.add_subcommand("design", "The orthogonal-array catalogue");
  design->require_subcommand(1);
  CLI::App* list = design->add_subcommand("list", "List the catalogue");
  CLI::App* show = design->add_subcommand("show", "Print an array");
  auto name = std::make_shared<std::string>();
  show->add_option("name", *name, "a catalogue name, e.g. \"L8(4^1 2^4)\"")->required();
  return {{show,
           [name] {
             return refusing_bad_data([&] {
               print_array(catalogue_array(*name));
               return kExitOk;
             });
           }},
          {list, [] { return print_catalogue(); }}};
}

}  // namespace repose::cli
