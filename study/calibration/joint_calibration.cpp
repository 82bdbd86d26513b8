#include "study/calibration/joint_calibration.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "study/aor/aor_test.hpp"
#include "study/calibration/joint_report.hpp"
#include "study/common/number_text.hpp"
#include "study/runner/runs_table.hpp"
#include "study/runner/study_runner.hpp"
#include "study/stats/f_distribution.hpp"

namespace repose::study {

namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;

// The first design: grid values per parameter, every combination.
std::vector<std::vector<double>> grid_points(const CalibrationDef& c) {
  std::vector<std::vector<double>> points{{}};
  for (const CalibrationParameter& p : c.parameters) {
    std::vector<std::vector<double>> next;
    for (const std::vector<double>& head : points) {
      for (std::size_t j = 0; j < c.grid; ++j) {
        std::vector<double> x = head;
        x.push_back(p.min +
                    (p.max - p.min) * static_cast<double>(j) / static_cast<double>(c.grid - 1));
        next.push_back(x);
      }
    }
    points = next;
  }
  return points;
}

// The tests the targets use, in the order of their first target.
std::vector<TestKind> tests_of(const CalibrationDef& c) {
  std::vector<TestKind> tests;
  for (const CalibrationTarget& t : c.targets) {
    if (std::find(tests.begin(), tests.end(), t.test) == tests.end()) tests.push_back(t.test);
  }
  return tests;
}

// The standard error a fit weighs a mean with: its own, never exactly 0 (identical replicates).
double fit_se(const SampleStats& s) {
  return std::max(s.se, 1e-6 * (std::abs(s.mean) + 1e-3));
}

// A study of the points for one test, into dir; appends each of the test's targets' evaluations.
// Returns false when interrupted (every finished simulation is kept).
bool evaluate_test(const CalibrationDef& c, TestKind test,
                   const std::vector<std::vector<double>>& points, std::size_t step,
                   const CalibrationRunOptions& options, JointOutcome& out) {
  CalibrationDef ct = c;
  ct.test = test;
  for (const CalibrationTarget& t : c.targets) {
    if (t.test == test) {
      ct.response = t.response;
      break;
    }
  }
  std::vector<CalibrationPoint> cpoints;
  for (const std::vector<double>& x : points) {
    CalibrationPoint p;
    p.values = x;
    cpoints.push_back(p);
  }
  char name[64];
  std::snprintf(name, sizeof name, "step_%02zu_%s", step, to_string(test));
  const StudyDesign d = points_design(ct, cpoints, c.name + " " + name);
  if (d.factors[0].levels.size() != points.size())
    throw std::logic_error("joint calibration: repeated points in one step");
  StudyRunOptions o;
  o.out_dir = out.out_dir + "/evaluations/" + name;
  o.jobs = options.jobs;
  o.quiet = options.quiet;
  o.interrupt = options.interrupt;
  if (run_study(d, o).interrupted) return false;
  out.simulations += d.array.runs() * d.replicates;
  const std::string path = o.out_dir + "/runs.csv";
  const RunsTable runs = read_runs_csv(path);
  for (std::size_t k = 0; k < c.targets.size(); ++k) {
    if (c.targets[k].test != test) continue;
    const std::optional<std::size_t> column = runs.result_column(c.targets[k].response);
    if (!column) throw std::runtime_error(path + ": no column " + c.targets[k].response);
    std::vector<JointEvaluation> e(points.size());
    for (std::size_t l = 0; l < points.size(); ++l) e[l] = {step, k, points[l], {}, {}, 0};
    for (const RunsRow& row : runs.rows) {
      JointEvaluation& at = e.at(d.run_levels(row.run)[0]);
      if (row.status == RunStatus::ok) {
        at.replicates.push_back(std::stod(row.results[*column]));
      } else {
        ++at.failed;
      }
    }
    for (JointEvaluation& at : e) {
      if (at.replicates.size() < 2) {
        throw std::runtime_error("joint calibration: only " + std::to_string(at.replicates.size()) +
                                 " of " + std::to_string(d.replicates) + " replicates of " + name +
                                 " succeeded at a point; see " + path);
      }
      at.response = sample_stats(at.replicates);
      out.evaluations.push_back(at);
    }
  }
  return true;
}

bool evaluate(const CalibrationDef& c, const std::vector<std::vector<double>>& points,
              std::size_t step, const CalibrationRunOptions& options, JointOutcome& out) {
  for (TestKind test : tests_of(c)) {
    if (!evaluate_test(c, test, points, step, options, out)) return false;
  }
  return true;
}

std::vector<double> lows(const CalibrationDef& c) {
  std::vector<double> v;
  for (const CalibrationParameter& p : c.parameters) v.push_back(p.min);
  return v;
}

std::vector<double> highs(const CalibrationDef& c) {
  std::vector<double> v;
  for (const CalibrationParameter& p : c.parameters) v.push_back(p.max);
  return v;
}

// Every target's response surface over the evaluations so far, and their joint solution.
JointStep solve(const CalibrationDef& c, JointOutcome& out) {
  out.surfaces.clear();
  std::vector<JointTarget> targets;
  JointStep step;
  for (std::size_t k = 0; k < c.targets.size(); ++k) {
    std::vector<SurfaceObservation> obs;
    for (const JointEvaluation& e : out.evaluations) {
      if (e.target == k) obs.push_back({e.values, e.response.mean, fit_se(e.response)});
    }
    out.surfaces.push_back(ResponseSurface::fit(obs, lows(c), highs(c)));
    step.surfaces.push_back(out.surfaces.back().describe());
    targets.push_back({c.targets[k].target.mean, c.targets[k].target.se});
  }
  step.solution = solve_joint(out.surfaces, targets, lows(c), highs(c));
  return step;
}

// The candidate rounded to 1e-4 of each parameter's range (readable labels, the same point when
// solved again).
std::vector<double> rounded(const CalibrationDef& c, const std::vector<double>& x) {
  std::vector<double> r(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double unit = (c.parameters[i].max - c.parameters[i].min) * 1e-4;
    r[i] = c.parameters[i].min + std::round((x[i] - c.parameters[i].min) / unit) * unit;
    r[i] = std::strtod(significant_digits_text(r[i], 6).c_str(), nullptr);
  }
  return r;
}

// Whether each target is met by the evaluations of `step`.
std::vector<bool> targets_met(const CalibrationDef& c, const JointOutcome& out, std::size_t step) {
  std::vector<bool> met(c.targets.size(), false);
  for (const JointEvaluation& e : out.evaluations) {
    if (e.step != step) continue;
    const CalibrationTarget& t = c.targets[e.target];
    const double k = t_critical_two_sided(0.05, static_cast<double>(e.response.n - 1));
    const double noise = k * std::hypot(e.response.se, t.target.se);
    met[e.target] = std::abs(e.response.mean - t.target.mean) <= std::max(t.tolerance, noise);
  }
  return met;
}

}  // namespace

const char* to_string(JointStatus status) {
  switch (status) {
    case JointStatus::converged:
      return "converged";
    case JointStatus::not_verified:
      return "not verified";
    case JointStatus::not_determined:
      return "not determined";
  }
  return "?";
}

JointOutcome run_joint_calibration(const CalibrationDef& c, const CalibrationRunOptions& options) {
  if (!c.joint()) throw ConfigError(c.path + ": not a joint calibration (one target)");
  const auto start = Clock::now();
  JointOutcome out;
  out.out_dir = options.out_dir.empty() ? "results/" + c.name : options.out_dir;
  fs::create_directories(out.out_dir);
  std::size_t step = 0;
  if (!evaluate(c, grid_points(c), step, options, out)) {
    out.interrupted = true;
    return out;
  }
  for (;;) {
    out.steps.push_back(solve(c, out));
    out.solution = out.steps.back().solution;
    if (step > 0) {
      out.met = targets_met(c, out, step);
      if (std::all_of(out.met.begin(), out.met.end(), [](bool m) { return m; })) {
        out.status = out.solution.kind == JointKind::point ? JointStatus::converged
                                                           : JointStatus::not_determined;
        break;
      }
    }
    if (out.solution.kind != JointKind::point) {
      out.status = JointStatus::not_determined;
      break;
    }
    if (step >= c.max_evaluations) {
      out.status = JointStatus::not_verified;
      break;
    }
    ++step;
    if (!options.quiet) {
      std::string at;
      for (std::size_t i = 0; i < c.parameters.size(); ++i)
        at += (i ? ", " : "") + c.parameters[i].name + " = " +
              significant_digits_text(out.solution.x[i], 4);
      std::fprintf(stderr, "step %zu: evaluating the solution of the fit, %s\n", step, at.c_str());
    }
    if (!evaluate(c, {rounded(c, out.solution.x)}, step, options, out)) {
      out.interrupted = true;
      return out;
    }
  }
  out.wall_time_s = std::chrono::duration<double>(Clock::now() - start).count();
  write_joint_report(c, out);
  return out;
}

std::string joint_calibration_plan(const CalibrationDef& c) {
  const std::vector<std::vector<double>> points = grid_points(c);
  std::string text = "joint calibration of " + std::to_string(c.parameters.size()) +
                     " parameters against " + std::to_string(c.targets.size()) + " targets:\n";
  for (const CalibrationTarget& t : c.targets) {
    text += "  " + t.name + ": " + t.response + " of the " + to_string(t.test) +
            " test = " + significant_digits_text(t.target.mean, 4) + " (se " +
            significant_digits_text(t.target.se, 3) + ")\n";
  }
  const std::size_t tests = tests_of(c).size();
  char line[320];
  std::snprintf(line, sizeof line,
                "step 0: a grid of %zu values per parameter, %zu points x %zu test%s x %zu "
                "replicates = %zu simulations; then at most %zu steps of one point each (%zu "
                "simulations each)\n",
                c.grid, points.size(), tests, tests == 1 ? "" : "s", c.replicates,
                points.size() * tests * c.replicates, c.max_evaluations, tests * c.replicates);
  text += line;
  for (TestKind test : tests_of(c)) {
    if (test != TestKind::aor) continue;
    const AorCostEstimate e = estimate_cost(c.base);
    std::snprintf(line, sizeof line,
                  "an AOR simulation of the base configuration: about %.0f s of one core "
                  "(docs/performance.md)\n",
                  e.wall_time_s);
    text += line;
  }
  return text;
}

}  // namespace repose::study
