#include "study/runner/study_analysis.hpp"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <sstream>

#include "study/common/config_error.hpp"
#include "study/runner/study_directory.hpp"
#include "study/runner/study_runner.hpp"

namespace repose::study {

AnalysisInput analysis_input(const StudyDesign& d, std::vector<std::vector<double>> y,
                             const std::string& response_name, std::vector<MissingValue> missing) {
  AnalysisInput in;
  in.array = d.array;
  for (const FactorDef& f : d.factors) {
    AnalysisFactor factor{f.name, f.label, f.column, {}};
    for (const LevelDef& level : f.levels) factor.levels.push_back(level.label);
    in.factors.push_back(factor);
  }
  in.objective = d.objective;
  in.response_name = response_name;
  in.y = std::move(y);
  in.missing = std::move(missing);
  return in;
}

ReportHeading report_heading(const StudyDesign& d) {
  return {d.name, describe_plan(d), d.full_factorial, {}};
}

ReportHeading report_heading(const StudyDesign& d, const RunsTable& runs) {
  ReportHeading h = report_heading(d);
  const std::optional<std::size_t> heap = runs.result_column("heap");
  if (!heap) return h;
  std::string jobs;
  std::size_t flat = 0;
  for (const RunsRow& row : runs.rows) {
    if (row.status != RunStatus::ok || row.results[*heap] != "flat") continue;
    jobs += (flat++ ? ", " : "") + std::to_string(row.run + 1) + "/" +
            std::to_string(row.replicate + 1);
  }
  if (flat > 0) {
    h.notes.push_back("**Flat heaps.** " + std::to_string(flat) + " job(s) (run/replicate " + jobs +
                      ") left particles on the plate with fewer than 3 contour columns on a "
                      "flank between the fit's bounds (`heap = flat` in runs.csv): each flank "
                      "is then fitted over all its occupied columns, and the angle is analysed "
                      "as a result, not a failure. A layer of free-flowing disks reads a few "
                      "degrees; a cohesive pile with short, ragged flanks can read much more "
                      "(see the job's pile.svg).");
  }
  return h;
}

namespace {

using Responses = std::vector<std::vector<std::optional<double>>>;  // [run][replicate]

// The response of each job, none for a failed or missing one; a job listed twice, or one not of
// the design, is refused.
Responses job_responses(const StudyDesign& d, const RunsTable& runs, const std::string& path) {
  const std::optional<std::size_t> column = runs.result_column(d.response);
  if (!column) throw ConfigError(path + ": no column " + d.response);
  Responses y(d.array.runs(), std::vector<std::optional<double>>(d.replicates));
  std::vector<std::vector<bool>> seen(d.array.runs(), std::vector<bool>(d.replicates, false));
  for (std::size_t i = 0; i < runs.rows.size(); ++i) {
    const RunsRow& row = runs.rows[i];
    const std::string at =
        path + ":" +
        (i < runs.lines.size() ? std::to_string(runs.lines[i]) : "row " + std::to_string(i + 1));
    if (row.run >= d.array.runs() || row.replicate >= d.replicates) {
      throw ConfigError(at + ": run " + std::to_string(row.run + 1) + ", replicate " +
                        std::to_string(row.replicate + 1) + " is not a job of the design (" +
                        std::to_string(d.array.runs()) + " runs, " + std::to_string(d.replicates) +
                        " replicates)");
    }
    if (seen[row.run][row.replicate]) {
      throw ConfigError(at + ": run " + std::to_string(row.run + 1) + ", replicate " +
                        std::to_string(row.replicate + 1) + " is listed twice");
    }
    seen[row.run][row.replicate] = true;
    const std::string& text = row.results[*column];
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (row.status == RunStatus::ok && !text.empty() && *end == '\0' && std::isfinite(v))
      y[row.run][row.replicate] = v;
  }
  return y;
}

}  // namespace

std::vector<std::vector<double>> responses_from_runs(const StudyDesign& d, const RunsTable& runs,
                                                     const std::string& path, MissingPolicy policy,
                                                     std::vector<MissingValue>* missing) {
  const Responses y = job_responses(d, runs, path);
  std::vector<std::vector<double>> out;
  std::string absent, hopeless;
  std::vector<MissingValue> estimated;
  for (std::size_t r = 0; r < y.size(); ++r) {
    double sum = 0;
    std::size_t have = 0;
    for (const std::optional<double>& v : y[r]) {
      if (v) {
        sum += *v;
        ++have;
      }
    }
    std::vector<double> row;
    for (std::size_t q = 0; q < y[r].size(); ++q) {
      if (y[r][q]) {
        row.push_back(*y[r][q]);
        continue;
      }
      if (!absent.empty()) absent.append(", ");
      absent.append(std::to_string(r + 1)).append("/").append(std::to_string(q + 1));
      const double estimate = have > 0 ? sum / static_cast<double>(have) : 0.0;
      estimated.push_back({r, q, estimate});
      row.push_back(estimate);
    }
    if (have == 0) hopeless.append(hopeless.empty() ? "" : ", ").append(std::to_string(r + 1));
    out.push_back(row);
  }
  if (!absent.empty() && policy == MissingPolicy::refuse) {
    throw ConfigError(path + ": no " + d.response + " for run/replicate " + absent +
                      " (missing or failed); the ANOVA needs every job. Re-run the study to "
                      "resume it, analyse the others with --missing run-mean (each missing "
                      "value replaced by its run's mean, one error degree of freedom less "
                      "each), or give the responses with --responses FILE.csv");
  }
  if (!hopeless.empty()) {
    throw ConfigError(path + ": run(s) " + hopeless + " have no " + d.response +
                      " in any replicate, so no missing-value estimate exists; re-run them");
  }
  if (missing) *missing = estimated;
  return out;
}

namespace {

// The value of "key = value" in a fingerprint.txt, or "".
std::string fingerprint_value(const std::string& text, const std::string& key) {
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (line.rfind(key + " = ", 0) == 0) return line.substr(key.size() + 3);
  }
  return "";
}

// Up to three lines that differ between what the results were made with and the design gives
// now, "'old' -> 'new'"; lines starting with '#' are skipped.
std::string differing_lines(const std::string& recorded, const std::string& now) {
  auto lines = [](const std::string& text) {
    std::vector<std::string> out;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) {
      if (line.empty() || line[0] != '#') out.push_back(line);
    }
    return out;
  };
  const std::vector<std::string> a = lines(recorded), b = lines(now);
  std::string out;
  int shown = 0;
  for (std::size_t i = 0; i < std::max(a.size(), b.size()) && shown < 3; ++i) {
    const std::string x = i < a.size() ? a[i] : "(none)", y = i < b.size() ? b[i] : "(none)";
    if (x == y) continue;
    out += std::string(shown++ ? "; " : "") + "'" + x + "' -> '" + y + "'";
  }
  return out;
}

}  // namespace

void check_results_belong_to(const StudyDesign& d, const std::string& dir) {
  const std::filesystem::path path = std::filesystem::path(dir) / "fingerprint.txt";
  if (!std::filesystem::exists(path)) return;
  const std::string recorded = read_text_file(path), now = study_fingerprint(d);
  if (recorded == now) return;
  const std::string jobs = fingerprint_value(recorded, "jobs");
  const std::string head = dir + " holds the results of another design or configuration than " +
                           d.path + " (fingerprint.txt differs): ";
  const std::string advice = "; analyse it with the design that made it (copied to " + dir +
                             "/design.toml), or run this one into another --out";
  if (jobs != std::to_string(d.array.runs() * d.replicates)) {
    throw ConfigError(head + "a differently sized design: the results have " + jobs +
                      " jobs (study " + fingerprint_value(recorded, "study") + "), the design " +
                      std::to_string(d.array.runs()) + " runs x " + std::to_string(d.replicates) +
                      " replicate(s) = " + std::to_string(d.array.runs() * d.replicates) + advice);
  }
  std::string what = differing_lines(read_text_file(std::filesystem::path(dir) / "plan.txt"),
                                     describe_plan(d) + "\n" + dry_run_table(d));
  if (!what.empty()) throw ConfigError(head + "the plan differs: " + what + advice);
  what = differing_lines(read_text_file(std::filesystem::path(dir) / "base.toml"),
                         to_toml(d.base, ""));
  if (!what.empty()) throw ConfigError(head + "the base configuration differs: " + what + advice);
  throw ConfigError(head + "the jobs' configurations or seeds differ" + advice);
}

std::vector<std::vector<double>> responses_from_runs_csv(const StudyDesign& d,
                                                         const std::string& path,
                                                         MissingPolicy policy,
                                                         std::vector<MissingValue>* missing) {
  if (!std::filesystem::exists(path))
    throw ConfigError(path + ": no results (run the study first)");
  check_results_belong_to(d, std::filesystem::path(path).parent_path().string());
  return responses_from_runs(d, read_runs_csv(path), path, policy, missing);
}

}  // namespace repose::study
