// Range analysis and ANOVA of an orthogonal experiment (paper section 5; DOMAIN.md sections 1, 4).
//
// Responses y[run][replicate] on an array's rows, factors assigned to some of its columns; the
// analysis knows nothing of how the responses were obtained (study/runner/study_analysis.hpp
// turns a study design and its runs.csv into an AnalysisInput). Range analysis for every column,
// assigned or empty: K (sum per level), k (mean per level), R = max k - min k. ANOVA with CF = T^2
// / N, SS_T = sum y^2 - CF, SS_j = sum_i K_ji^2 / n_ji - CF; the error from the empty columns
// (computed as the between-run sum of squares less the factors', so that an unsaturated array's
// hidden degrees of freedom count too) and, with replicates, the pure error between replicates;
// both are shown and combined. p-values from GSL's upper tail, critical values F_alpha at
// 0.01, 0.05, 0.10, 0.25. Pooling moves named factors, or those with F < 1, into the error; the
// unpooled table is kept beside the pooled one.
//
// Interactions get their own row where the data can tell them from the error: in a full
// factorial with replicates, the between-run variation the factors leave is their interaction
// (A x B), tested against the pure error; in an array where two assigned columns' interaction is
// orthogonal to every other column (L18's columns 1 and 2), its SS is the two-way table's less
// the two factors'. Without replicates a full factorial's interaction stays the error (there is
// nothing else to test it against), as the report says.
//
// The prediction at the optimum (Taguchi; Ross, "Taguchi Techniques for Quality Engineering",
// 2nd ed., ch. 5 and 11): mu = T_bar + sum over the significant factors (k_best - T_bar),
// n_eff = N / (1 + sum of their df); CI_1 = sqrt(F_alpha(1, f_e) V_e / n_eff), the confidence
// interval of the mean response at those levels, and CI_2 = sqrt(F_alpha(1, f_e) V_e (1 / n_eff
// + 1 / r)), the prediction interval of the mean of r confirmation runs (Ross numbers these CI_2
// and CI_3, his CI_1 being the interval of one level mean).
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "study/analysis/objective.hpp"
#include "study/common/config_error.hpp"
#include "study/doe/orthogonal_array.hpp"

namespace repose::study {

inline constexpr std::array<double, 4> kAlphas = {0.01, 0.05, 0.10, 0.25};

struct ColumnRange {
  std::size_t column = 0;      // 0-based
  std::string factor;          // empty for an empty column
  std::vector<double> K, k;    // per level
  std::vector<std::size_t> n;  // observations per level
  double R = 0;
  std::size_t optimal_level = 0;  // 0-based, by the objective
};

struct AnovaRow {
  std::string source;
  double ss = 0;
  double df = 0;
  double ms = 0;
  std::optional<double> f, p;                     // factors only, when the error has df
  std::optional<std::array<double, 4>> critical;  // F_alpha(df, df_error) for kAlphas
  std::optional<double> contribution_percent;     // pure: (SS - df MS_e) / SS_T, may be < 0
  std::optional<double> share_percent;            // plain: SS / SS_T
};

struct AnovaTable {
  std::vector<AnovaRow> factors;
  std::vector<AnovaRow> interactions;  // "A x B", tested like the factors (see the file comment)
  AnovaRow empty_error;                // "error (empty columns)"
  AnovaRow pure_error;                 // "error (replicates)"
  AnovaRow error;  // "error (combined)" plus pooled factors: the F tests' denominator
  AnovaRow total;
  std::vector<std::string> pooled;
  std::string error_note;  // why there is no F test, and what would give one
};

// The predicted response at the best levels of some factors (the file comment gives the
// formulas).
struct Prediction {
  std::vector<std::string> factors;  // whose best levels it combines; none: the grand mean
  double value = 0;
  double effective_n = 0;      // n_eff = N / (1 + sum of those factors' df)
  double mean_half_width = 0;  // CI_1: confidence interval of the mean response
  double confirmation_half_width =
      0;  // CI_2: prediction interval of the mean of r confirmation runs
  std::size_t confirmation_runs = 1;  // r
  double alpha = 0.05;                // both at 1 - alpha
};

// A job whose response is missing (failed or not run) and what stands in for it.
struct MissingValue {
  std::size_t run, replicate;  // 0-based
  double estimate;             // the mean of the run's other replicates
};

// A factor as the analysis sees it: the array column it is assigned to and its levels.
struct AnalysisFactor {
  std::string name;                 // "A"
  std::string label;                // "Particle size range (um)"
  std::size_t column = 0;           // 0-based column of the array
  std::vector<std::string> levels;  // the label of each level, level 1 first
};

struct AnalysisInput {
  OrthogonalArray array;
  std::vector<AnalysisFactor> factors;
  Objective objective = Objective::smaller;
  std::string response_name;
  std::vector<std::vector<double>> y;  // y[run][replicate], in the array's row order
  std::vector<MissingValue> missing;   // the entries of y that are estimates
};

struct Analysis {
  std::string response_name;
  std::size_t runs = 0, replicates = 0;
  std::vector<MissingValue> missing;  // estimated entries of y
  double grand_mean = 0;
  std::vector<ColumnRange> ranges;  // every column of the array
  std::vector<std::string> rank;    // factor names by R, largest first
  AnovaTable unpooled;
  std::optional<AnovaTable> pooled;  // when pooling was asked for and changed something
  // Against the table used for F (pooled, when it exists): the factors significant at alpha, the
  // prediction from those, and the prediction from every tested factor (shown only as such).
  double alpha = 0.05;
  std::vector<std::string> significant;
  std::optional<Prediction> optimum;
  std::optional<Prediction> optimum_all_factors;
  // With replicates: 95 % confidence half-width of each level mean (per factor, per level).
  std::vector<std::vector<double>> level_mean_half_width;
};

// What the analysis is asked beyond the data: pooling, the significance level, confirmations.
struct PoolRequest {
  std::vector<std::string> factors;   // explicit: factor names or interaction names ("A x B")
  bool f_below_one = false;           // the rule: every factor or interaction with F < 1
  double alpha = 0.05;                // significance level, and the intervals' 1 - confidence
  std::size_t confirmation_runs = 1;  // r of CI_2
};

// What the analysis of a study's runs.csv does with missing jobs.
enum class MissingPolicy {
  refuse,   // no analysis (the default)
  run_mean  // the missing-value estimate: the mean of the run's other replicates, which
            // minimises the error sum of squares; the error and total lose one degree of
            // freedom per estimated value (Yates's missing-plot technique, one-way case)
};
MissingPolicy parse_missing_policy(const std::string& text);  // "refuse" | "run-mean"

// Every run needs the same number of replicates (>= 1). input.missing lists the entries of y
// that are estimates (MissingPolicy::run_mean): each takes one degree of freedom from the
// replicate error and the total, and the report names them. Throws ConfigError for responses
// that do not fit the array and for a pooled factor the input does not have.
Analysis analyze(const AnalysisInput& input, const PoolRequest& pool = {});

// The analysis of a study's responses and, with replicates, of each run's signal-to-noise ratio
// (analysed the same way; a larger S/N is always better): what the report shows.
struct StudyAnalysis {
  AnalysisInput input;
  Analysis response;
  std::optional<Analysis> signal_to_noise;  // with replicates
};
StudyAnalysis analyze_study(AnalysisInput input, const PoolRequest& pool = {});

// Taguchi signal-to-noise ratio of one run's replicates, in dB.
double signal_to_noise(Objective objective, const std::vector<double>& replicates);

// Responses from a CSV with a header, a `run` column (1-based, in the array's row order) and one
// or more response columns (one per replicate). Throws ConfigError naming file and line.
// response_name receives the header of the first response column.
std::vector<std::vector<double>> read_responses_csv(const std::string& path, std::size_t runs,
                                                    std::string* response_name = nullptr);
// What the report says of the study beyond its numbers.
struct ReportHeading {
  std::string study_name;
  std::string plan;             // the plan in words (describe_plan)
  bool full_factorial = false;  // the empty columns hold the factors' interactions
  // Paragraphs about the data (Markdown), printed after the response line: e.g. which jobs
  // measured a flat heap.
  std::vector<std::string> notes;
};

// Outputs: range.csv, anova.csv, report.md, main_effects.svg in dir; the console summary.
void write_analysis(const StudyAnalysis& analysis, const ReportHeading& heading,
                    const std::string& dir);
std::string console_summary(const StudyAnalysis& analysis);

}  // namespace repose::study
