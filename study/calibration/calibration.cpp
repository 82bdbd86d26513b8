#include "study/calibration/calibration.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <sstream>

#include "study/aor/aor_test.hpp"
#include "study/calibration/calibration_report.hpp"
#include "study/common/number_text.hpp"
#include "study/common/toml_file.hpp"
#include "study/runner/runs_table.hpp"
#include "study/runner/study_runner.hpp"

namespace repose::study {

namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;

struct Interrupted {};

CalibrationPoint point_at(double x) {
  CalibrationPoint p;
  p.values = {x};
  return p;
}

std::string point_label(const CalibrationDef& c, const CalibrationPoint& p) {
  std::string label;
  for (std::size_t i = 0; i < c.parameters.size(); ++i) {
    label += (i ? ";" : "") + c.parameters[i].name + "=" + toml_float_text(p.values[i]);
  }
  return label;
}

// Runs the points as one study in dir and fills in their responses. Returns false when
// interrupted (every finished job is kept).
bool run_points(const CalibrationDef& c, std::vector<CalibrationPoint>& points,
                const std::string& name, const std::string& dir,
                const CalibrationRunOptions& options, std::size_t* simulations,
                std::size_t first_replicate = 0, std::size_t replicates = 0) {
  const StudyDesign d = points_design(c, points, name, first_replicate, replicates);
  StudyRunOptions o;
  o.out_dir = dir;
  o.jobs = options.jobs;
  o.quiet = options.quiet;
  o.interrupt = options.interrupt;
  const StudyRunSummary s = run_study(d, o);
  if (s.interrupted) return false;
  // Responses per level, from runs.csv.
  const std::string path = dir + "/runs.csv";
  const RunsTable runs = read_runs_csv(path);
  const std::optional<std::size_t> value_c = runs.result_column(c.response);
  if (!value_c) throw std::runtime_error(path + ": no column " + c.response);
  std::vector<std::vector<double>> values(d.factors[0].levels.size());
  std::vector<std::size_t> failed(values.size(), 0);
  std::vector<std::string> failure(values.size());
  for (const RunsRow& row : runs.rows) {
    if (row.run >= d.array.runs()) throw std::runtime_error(path + ": a run not of " + name);
    const std::size_t level = d.run_levels(row.run)[0];
    if (row.status == RunStatus::ok) {
      values[level].push_back(std::stod(row.results[*value_c]));
    } else {
      ++failed[level];
      if (failure[level].empty()) failure[level] = row.failure;
    }
  }
  // Map points to levels by label (one_at_a_time points may repeat).
  std::map<std::string, std::size_t> level_of;
  for (std::size_t l = 0; l < d.factors[0].levels.size(); ++l)
    level_of[d.factors[0].levels[l].label] = l;
  for (CalibrationPoint& p : points) {
    const std::size_t l = level_of.at(point_label(c, p));
    p.failed = failed[l];
    p.failure = failure[l];
    if (values[l].size() < 2) {
      throw std::runtime_error(
          "calibration point " + point_label(c, p) + ": only " + std::to_string(values[l].size()) +
          " of " + std::to_string(d.replicates) + " replicates succeeded" +
          (failure[l].empty() ? std::string() : " (" + failure[l] + ")") + "; see " + path);
    }
    p.replicates = values[l];
    p.response = sample_stats(values[l]);
  }
  if (simulations) *simulations += d.array.runs() * d.replicates;
  return true;
}

// Crossings of the target along one run of points ordered by the solved parameter.
void crossings_along(const CalibrationDef& c, const std::vector<const CalibrationPoint*>& line,
                     std::size_t parameter, std::vector<Crossing>& out) {
  const double T = c.target.mean;
  for (std::size_t i = 0; i + 1 < line.size(); ++i) {
    const double da = line[i]->response.mean - T, db = line[i + 1]->response.mean - T;
    const bool last = i + 2 == line.size();
    if (da * db < 0 || da == 0 || (last && db == 0)) {
      const bool at_b = da != 0 && db == 0;
      const NoisyEvaluation a{line[i]->values[parameter], line[i]->replicates, line[i]->response};
      const NoisyEvaluation b{line[i + 1]->values[parameter], line[i + 1]->replicates,
                              line[i + 1]->response};
      Crossing x = interpolate_crossing(a, b, c.target);
      // Printed to the decimal below the uncertainty's leading digit (0.449 +- 0.15).
      if (std::isfinite(x.x_se) && x.x_se > 0) {
        const int decimals = std::max(0, 2 - static_cast<int>(std::floor(std::log10(x.x_se))) - 1);
        x.x = std::strtod(decimals_text(x.x, decimals).c_str(), nullptr);
      }
      if (da == 0 || at_b) {
        const CalibrationPoint* p = at_b ? line[i + 1] : line[i];
        x.x = p->values[parameter];
      }
      x.parameter = parameter;
      x.values = line[i]->values;
      x.values[parameter] = x.x;
      out.push_back(x);
      if (at_b) ++i;  // counted here, not again as the next segment's start
    }
  }
}

// The values of parameter i consistent with the target along a line of points (target_set.hpp),
// paired by seed unless a replicate failed; a point answer is printed to the decimal below its
// uncertainty's leading digit.
TargetSet line_target_set(const CalibrationDef& c, const std::vector<const CalibrationPoint*>& line,
                          std::size_t i) {
  std::vector<NoisyEvaluation> e;
  bool paired = true;
  for (const CalibrationPoint* p : line) {
    e.push_back({p->values[i], p->replicates, p->response});
    if (p->failed > 0) paired = false;
  }
  if (e.size() < 2) {
    throw ConfigError(c.path + ": parameter " + c.parameters[i].name +
                      " needs at least two sweep values");
  }
  TargetSet s = target_set(e, {c.target.mean, c.target.se}, paired);
  if (s.is_point() && std::isfinite(s.u) && s.u > 0) {
    const int decimals = std::max(0, 2 - static_cast<int>(std::floor(std::log10(s.u))) - 1);
    s.x = std::strtod(decimals_text(s.x, decimals).c_str(), nullptr);
  }
  return s;
}

}  // namespace

double config_number(const TestConfig& config, const std::string& key) {
  const toml::table t = toml::parse(to_toml(config, ""));
  const auto v = t.at_path(key).value<double>();
  if (!v) throw ConfigError(key + " is not a numeric key");
  return *v;
}

std::vector<CalibrationPoint> sweep_points(const CalibrationDef& c) {
  std::vector<double> base;
  for (const CalibrationParameter& p : c.parameters)
    base.push_back(config_number(c.base, p.keys[0]));
  std::vector<CalibrationPoint> points;
  if (c.sweep_mode == SweepMode::one_at_a_time || c.parameters.size() == 1) {
    for (std::size_t i = 0; i < c.parameters.size(); ++i) {
      for (double v : c.parameters[i].sweep) {
        CalibrationPoint p;
        p.values = base;
        p.values[i] = v;
        p.swept = i;
        points.push_back(p);
      }
    }
    return points;
  }
  std::vector<int> levels;
  for (const CalibrationParameter& p : c.parameters)
    levels.push_back(static_cast<int>(p.sweep.size()));
  const OrthogonalArray grid = full_factorial(levels);  // last parameter fastest
  for (const std::vector<int>& row : grid.rows) {
    CalibrationPoint p;
    for (std::size_t i = 0; i < row.size(); ++i)
      p.values.push_back(c.parameters[i].sweep[static_cast<std::size_t>(row[i] - 1)]);
    points.push_back(p);
  }
  return points;
}

StudyDesign points_design(const CalibrationDef& c, const std::vector<CalibrationPoint>& points,
                          const std::string& name, std::size_t first_replicate,
                          std::size_t replicates) {
  StudyDesign d;
  d.path = c.path;
  d.name = name;
  d.base_path = c.base_path;
  d.base = c.base;
  d.array_spec = "full_factorial";
  d.replicates = replicates > 0 ? replicates : c.replicates;
  d.first_replicate = first_replicate;
  d.seed = c.seed;
  d.test = c.test;
  d.response = c.response;
  d.common_seeds = true;
  FactorDef f;
  f.name = "point";
  f.label = "calibration point";
  std::map<std::string, bool> seen;
  for (const CalibrationPoint& p : points) {
    LevelDef level;
    level.label = point_label(c, p);
    if (seen[level.label]) continue;
    seen[level.label] = true;
    TestConfig probe = c.base;
    for (std::size_t i = 0; i < c.parameters.size(); ++i) {
      for (const std::string& key : c.parameters[i].keys) {
        level.set.emplace_back(key, toml_float_text(p.values[i]));
        apply_key(probe, key, toml_float_text(p.values[i]),
                  c.path + ": parameter " + c.parameters[i].name);
      }
    }
    try {
      validate(probe);
    } catch (const ConfigError& e) {
      throw ConfigError(c.path + ": the point " + level.label +
                        " gives an invalid configuration: " + e.what());
    }
    f.levels.push_back(level);
  }
  d.factors.push_back(f);
  d.array = full_factorial({static_cast<int>(d.factors[0].levels.size())});
  return d;
}

Crossing interpolate_crossing(const NoisyEvaluation& a, const NoisyEvaluation& b,
                              const SampleStats& target) {
  Crossing x;
  const double dm = b.response.mean - a.response.mean;
  const double w = dm != 0 ? (target.mean - a.response.mean) / dm : 0.5;
  x.x = a.x + w * (b.x - a.x);
  x.x_se = dm != 0 ? std::abs((b.x - a.x) / dm) *
                         std::sqrt((1 - w) * (1 - w) * a.response.se * a.response.se +
                                   w * w * b.response.se * b.response.se + target.se * target.se)
                   : INFINITY;
  return x;
}

SweepOutcome run_calibration_sweep(const CalibrationDef& c, const CalibrationRunOptions& options) {
  const auto start = Clock::now();
  SweepOutcome out;
  out.out_dir = options.out_dir.empty() ? "results/" + c.name : options.out_dir;
  out.points = sweep_points(c);
  if (!run_points(c, out.points, c.name + "_sweep", out.out_dir + "/sweep", options,
                  &out.simulations)) {
    out.interrupted = true;
    return out;
  }
  const bool one_dimensional = c.sweep_mode == SweepMode::one_at_a_time || c.parameters.size() == 1;
  if (one_dimensional) {
    for (std::size_t i = 0; i < c.parameters.size(); ++i) {
      std::vector<const CalibrationPoint*> line;
      for (const CalibrationPoint& p : out.points) {
        if (p.swept == i) line.push_back(&p);
      }
      crossings_along(c, line, i, out.crossings);
      out.sets.push_back(line_target_set(c, line, i));
    }
  } else {
    const std::size_t last = c.parameters.size() - 1, n = c.parameters[last].sweep.size();
    for (std::size_t k = 0; k < out.points.size(); k += n) {
      std::vector<const CalibrationPoint*> line;
      for (std::size_t j = 0; j < n; ++j) line.push_back(&out.points[k + j]);
      crossings_along(c, line, last, out.crossings);
    }
  }
  out.wall_time_s = std::chrono::duration<double>(Clock::now() - start).count();
  out.calibrated_written = write_sweep_report(c, out);
  return out;
}

AutoOutcome run_automatic_calibration(const CalibrationDef& c,
                                      const CalibrationRunOptions& options) {
  if (c.parameters.size() != 1) {
    throw ConfigError(
        c.path + ": automatic calibration adjusts one parameter and this file has " +
        std::to_string(c.parameters.size()) +
        ": with one response the answer is not unique (a line of combinations "
        "gives the target). Run it with --sweep (with sweep_mode = \"grid\" the sweep "
        "writes that line, iso_aor.csv), or keep one [[parameter]]");
  }
  const auto start = Clock::now();
  AutoOutcome out;
  out.out_dir = options.out_dir.empty() ? "results/" + c.name : options.out_dir;
  const CalibrationParameter& p = c.parameters[0];
  std::size_t step = 0;
  NoisyEvaluator evaluate = [&](const std::vector<double>& xs, std::size_t first,
                                std::size_t count) {
    ++step;
    char tag[32];
    std::snprintf(tag, sizeof tag, "step_%02zu", step);
    std::vector<CalibrationPoint> points;
    std::string values;
    for (double x : xs) {
      points.push_back(point_at(x));
      values += (values.empty() ? "" : ", ") + toml_float_text(x);
    }
    if (!options.quiet) {
      std::fprintf(stderr, "calibration %s: %s = %s, replicates %zu to %zu\n", tag, p.name.c_str(),
                   values.c_str(), first + 1, first + count);
    }
    if (!run_points(c, points, c.name + "_" + tag, out.out_dir + "/evaluations/" + tag, options,
                    nullptr, first, count)) {
      throw Interrupted{};
    }
    std::vector<std::vector<double>> stats;
    for (const CalibrationPoint& q : points) {
      if (q.failed > 0) {
        throw std::runtime_error("calibration " + std::string(tag) + ": " +
                                 std::to_string(q.failed) + " replicate(s) at " + p.name + " = " +
                                 toml_float_text(q.values[0]) + " failed (" + q.failure +
                                 "); the automatic calibration pairs every replicate. See " +
                                 out.out_dir + "/evaluations/" + tag + "/runs.csv");
      }
      stats.push_back(q.replicates);
    }
    return stats;
  };
  NoisyRootOptions o;
  o.target = c.target.mean;
  o.target_se = c.target.se;
  o.tolerance = c.tolerance;
  o.max_evaluations = c.max_evaluations;
  o.resolution = std::pow(10.0, std::floor(std::log10((p.max - p.min) * 1e-3)));
  o.paired = true;
  o.replicates = c.replicates;
  o.max_replicates = c.max_replicates;
  if (!options.quiet) {
    // Every replicate so far: the last line of a value is the mean and n the table shows.
    o.on_evaluation = [&](const NoisyEvaluation& e, bool settled) {
      std::fprintf(stderr, "  %s = %s: %s %.4g +- %.3g (95 %%, n = %zu)%s\n", p.name.c_str(),
                   toml_float_text(e.x).c_str(), c.response.c_str(), e.response.mean,
                   e.response.half_width, e.response.n,
                   settled ? "" : "; the target is inside the interval: more replicates");
    };
  }
  try {
    out.root = find_noisy_root(p.min, p.max, evaluate, o);
  } catch (const Interrupted&) {
    out.interrupted = true;
    return out;
  }
  out.wall_time_s = std::chrono::duration<double>(Clock::now() - start).count();
  out.calibrated_written = write_auto_report(c, out);
  return out;
}

std::string calibration_plan(const CalibrationDef& c, bool sweep) {
  std::ostringstream s;
  char line[256];
  std::snprintf(line, sizeof line,
                "calibration %s: target %s = %.4g (sd %.3g, n = %zu), %zu replicates per value\n",
                c.name.c_str(), c.response.c_str(), c.target.mean, c.target.sd, c.target.n,
                c.replicates);
  s << line;
  if (sweep) {
    const StudyDesign d = points_design(c, sweep_points(c), c.name + "_sweep");
    s << "sweep (" << (c.sweep_mode == SweepMode::grid ? "grid" : "one at a time")
      << "): " << d.factors[0].levels.size() << " points x " << c.replicates << " replicates\n"
      << dry_run_table(d);
    return s.str();
  }
  if (c.parameters.size() != 1) {
    s << "automatic calibration needs exactly one [[parameter]]; use --sweep\n";
    return s.str();
  }
  const CalibrationParameter& p = c.parameters[0];
  const std::vector<CalibrationPoint> ends = {point_at(p.min), point_at(p.max)};
  const StudyDesign d = points_design(c, ends, c.name + "_ends");
  double worst = 0;
  for (std::size_t r = 0; r < d.array.runs(); ++r)
    worst = std::max(worst, estimate_cost(d.run_config(r, 0)).wall_time_s);
  const std::size_t most = c.max_evaluations * c.max_replicates;
  std::snprintf(line, sizeof line,
                "automatic: %s in [%s, %s], tolerance %.3g; at most %zu values, %zu to %zu "
                "replicates each (at most %zu simulations, each about %.0f s of one core or "
                "less: %.0f s in all at most)\n",
                p.name.c_str(), toml_float_text(p.min).c_str(), toml_float_text(p.max).c_str(),
                c.tolerance, c.max_evaluations, c.replicates, c.max_replicates, most, worst,
                worst * static_cast<double>(most));
  s << line << dry_run_table(d);
  return s.str();
}

}  // namespace repose::study
