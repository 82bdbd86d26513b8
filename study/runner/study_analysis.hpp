// A study's design and results turned into the analysis's inputs (study/analysis/analysis.hpp):
// the array, the factors' columns and level labels, the objective, and the responses of
// DIR/runs.csv.
#pragma once

#include <string>
#include <vector>

#include "study/analysis/analysis.hpp"
#include "study/runner/design.hpp"
#include "study/runner/runs_table.hpp"

namespace repose::study {

// The analysis of responses y[run][replicate] of the design, `missing` of them estimates.
AnalysisInput analysis_input(const StudyDesign& design, std::vector<std::vector<double>> y,
                             const std::string& response_name,
                             std::vector<MissingValue> missing = {});
ReportHeading report_heading(const StudyDesign& design);
// The heading with notes on the jobs of a runs table: the jobs whose heap was flat (heap = flat:
// particles stay on the plate but the flanks are too short to fit; the angle is what the contour
// gives, a few degrees at most).
ReportHeading report_heading(const StudyDesign& design, const RunsTable& runs);

// The design's response of every job in a runs table (read from `path`, named in the errors).
// Missing or failed jobs are refused, naming them, unless the policy is run_mean: each is then
// replaced by the mean of its run's other replicates and listed in *missing (a run with none
// left is refused).
std::vector<std::vector<double>> responses_from_runs(const StudyDesign& design,
                                                     const RunsTable& runs, const std::string& path,
                                                     MissingPolicy policy = MissingPolicy::refuse,
                                                     std::vector<MissingValue>* missing = nullptr);
// Refuses (ConfigError) a results directory whose fingerprint.txt says another design or
// configuration made it, naming what differs: a differently sized design, the plan's lines
// (array, factors, levels, values set), the base configuration's; none: nothing to check.
void check_results_belong_to(const StudyDesign& design, const std::string& dir);
// responses_from_runs of DIR/runs.csv, after check_results_belong_to(DIR); a missing file is
// refused ("run the study first").
std::vector<std::vector<double>> responses_from_runs_csv(
    const StudyDesign& design, const std::string& runs_csv_path,
    MissingPolicy policy = MissingPolicy::refuse, std::vector<MissingValue>* missing = nullptr);

}  // namespace repose::study
