#include "study/analysis/analysis.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numeric>
#include <sstream>

#include "study/common/config_error.hpp"
#include "study/common/csv.hpp"
#include "study/stats/f_distribution.hpp"

namespace repose::study {

double signal_to_noise(Objective objective, const std::vector<double>& y) {
  const double n = static_cast<double>(y.size());
  if (objective == Objective::smaller) {
    double s = 0;
    for (double v : y) s += v * v;
    return -10 * std::log10(s / n);  // smaller-the-better
  }
  if (objective == Objective::larger) {
    double s = 0;
    for (double v : y) s += 1 / (v * v);
    return -10 * std::log10(s / n);  // larger-the-better
  }
  const double mean = std::accumulate(y.begin(), y.end(), 0.0) / n;  // nominal-the-best
  double var = 0;
  for (double v : y) var += (v - mean) * (v - mean);
  var /= (n - 1);
  return 10 * std::log10(mean * mean / var);
}

namespace {

AnovaRow error_row(const std::string& name, double ss, double df) {
  AnovaRow r;
  r.source = name;
  r.ss = std::max(0.0, ss);
  r.df = df;
  if (df > 0) r.ms = r.ss / df;
  return r;
}

// Fills the F tests and contributions of `t` against t.error.
void finish_table(AnovaTable& t, std::size_t runs, std::size_t replicates) {
  const double df_e = t.error.df, ms_e = t.error.ms;
  for (AnovaRow& row : t.factors) {
    row.f.reset();
    row.p.reset();
    row.critical.reset();
    row.contribution_percent.reset();
    if (df_e > 0 && ms_e > 0) {
      row.f = row.ms / ms_e;
      row.p = f_upper_tail(*row.f, row.df, df_e);
      std::array<double, 4> c{};
      for (std::size_t a = 0; a < kAlphas.size(); ++a) c[a] = f_critical(kAlphas[a], row.df, df_e);
      row.critical = c;
      row.contribution_percent = 100 * (row.ss - row.df * ms_e) / t.total.ss;
    }
  }
  t.error_note.clear();
  if (df_e <= 0) {
    t.error_note = "The error has no degrees of freedom: the " + std::to_string(runs) +
                   " runs are used up by the factors" +
                   (replicates < 2 ? " and there are no replicates" : "") +
                   ". No F test is possible; add replicates (--replicates 2), pool a small factor "
                   "(--pool NAME), or use a larger array.";
  } else if (!(ms_e > 0)) {
    t.error_note = "The error sum of squares is zero: the F ratios are undefined.";
  }
}

}  // namespace

MissingPolicy parse_missing_policy(const std::string& text) {
  if (text == "refuse") return MissingPolicy::refuse;
  if (text == "run-mean") return MissingPolicy::run_mean;
  throw ConfigError("--missing takes refuse or run-mean, got '" + text + "'");
}

namespace {

// Sums over the responses: T, sum y^2 and the between-run sum (sum_runs T_run^2 / r).
struct ResponseSums {
  double total = 0, squares = 0, between = 0;
};

ResponseSums response_sums(const std::vector<std::vector<double>>& y, double r) {
  ResponseSums s;
  for (const auto& run : y) {
    const double t = std::accumulate(run.begin(), run.end(), 0.0);
    s.total += t;
    s.between += t * t / r;
    for (double v : run) s.squares += v * v;
  }
  return s;
}

// The range analysis of column c (eq. 17): K and k per level, R, the optimal level.
ColumnRange column_range(const AnalysisInput& in, std::size_t c, double grand_mean) {
  ColumnRange cr;
  cr.column = c;
  for (const AnalysisFactor& f : in.factors) {
    if (f.column == c) cr.factor = f.name;
  }
  const auto levels = static_cast<std::size_t>(in.array.levels[c]);
  const std::size_t replicates = in.y.front().size();
  cr.K.assign(levels, 0);
  cr.n.assign(levels, 0);
  for (std::size_t run = 0; run < in.y.size(); ++run) {
    const auto level = static_cast<std::size_t>(in.array.rows[run][c] - 1);
    for (double v : in.y[run]) cr.K[level] += v;
    cr.n[level] += replicates;
  }
  for (std::size_t i = 0; i < levels; ++i) cr.k.push_back(cr.K[i] / static_cast<double>(cr.n[i]));
  const auto [lo, hi] = std::minmax_element(cr.k.begin(), cr.k.end());
  cr.R = *hi - *lo;
  if (in.objective == Objective::smaller) {
    cr.optimal_level = static_cast<std::size_t>(lo - cr.k.begin());
  } else if (in.objective == Objective::larger) {
    cr.optimal_level = static_cast<std::size_t>(hi - cr.k.begin());
  } else {
    // Nominal-the-best without a target: the level mean closest to the grand mean.
    std::size_t best = 0;
    for (std::size_t i = 1; i < levels; ++i) {
      if (std::abs(cr.k[i] - grand_mean) < std::abs(cr.k[best] - grand_mean)) best = i;
    }
    cr.optimal_level = best;
  }
  return cr;
}

// The ANOVA (eq. 18, with the correct degrees of freedom) of the factors' columns.
AnovaTable anova_table(const Analysis& a, const std::vector<const ColumnRange*>& assigned,
                       const ResponseSums& sums, double estimated) {
  const double r = static_cast<double>(a.replicates);
  const double n_total = static_cast<double>(a.runs) * r;
  const double cf = sums.total * sums.total / n_total;  // CF = T^2 / N
  AnovaTable t;
  double factor_ss = 0, factor_df = 0;
  for (const ColumnRange* cr : assigned) {
    double ss = -cf;
    for (std::size_t i = 0; i < cr->K.size(); ++i)
      ss += cr->K[i] * cr->K[i] / static_cast<double>(cr->n[i]);
    AnovaRow row;
    row.source = cr->factor;
    row.ss = std::max(0.0, ss);
    row.df = static_cast<double>(cr->K.size() - 1);
    row.ms = row.ss / row.df;
    factor_ss += row.ss;
    factor_df += row.df;
    t.factors.push_back(row);
  }
  const double ss_runs = sums.between - cf;
  t.empty_error = error_row("error (empty columns)", ss_runs - factor_ss,
                            static_cast<double>(a.runs - 1) - factor_df);
  // Each estimated value adds nothing to the replicate error and takes one degree of freedom.
  t.pure_error = error_row("error (replicates)", sums.squares - sums.between,
                           static_cast<double>(a.runs) * (r - 1) - estimated);
  // The F tests' error: both terms combined, named after the one there is if only one has df.
  const char* error_name = t.pure_error.df <= 0    ? "error (empty columns)"
                           : t.empty_error.df <= 0 ? "error (replicates)"
                                                   : "error (combined)";
  t.error =
      error_row(error_name, t.empty_error.ss + t.pure_error.ss, t.empty_error.df + t.pure_error.df);
  t.total = error_row("total", sums.squares - cf, n_total - 1 - estimated);
  finish_table(t, a.runs, a.replicates);
  return t;
}

// The table with the factors asked for (by name, or by F < 1) moved into the error; none when
// none is.
std::optional<AnovaTable> pooled_table(const AnovaTable& t, const PoolRequest& pool,
                                       std::size_t runs, std::size_t replicates) {
  std::vector<std::string> to_pool = pool.factors;
  for (const std::string& name : to_pool) {
    if (std::none_of(t.factors.begin(), t.factors.end(),
                     [&name](const AnovaRow& row) { return row.source == name; })) {
      throw ConfigError("--pool: the design has no factor '" + name + "'");
    }
  }
  if (pool.f_below_one) {
    for (const AnovaRow& row : t.factors) {
      if (row.f && *row.f < 1 &&
          std::find(to_pool.begin(), to_pool.end(), row.source) == to_pool.end()) {
        to_pool.push_back(row.source);
      }
    }
  }
  if (to_pool.empty()) return std::nullopt;
  AnovaTable p = t;
  p.factors.clear();
  double ss = t.error.ss, df = t.error.df;
  for (const AnovaRow& row : t.factors) {
    if (std::find(to_pool.begin(), to_pool.end(), row.source) != to_pool.end()) {
      ss += row.ss;
      df += row.df;
      p.pooled.push_back(row.source);
    } else {
      p.factors.push_back(row);
    }
  }
  std::string name = "error (pooled:";
  for (const std::string& s : p.pooled) name += " " + s;
  p.error = error_row(name + ")", ss, df);
  finish_table(p, runs, replicates);
  return p;
}

// The predicted optimum (DOMAIN.md section 4) from the factors tested in the table used for F,
// and with replicates the 95 % half-width of each level mean.
void optimum_and_intervals(Analysis& a, const std::vector<const ColumnRange*>& assigned) {
  const AnovaTable& used = a.pooled ? *a.pooled : a.unpooled;
  const double n_total = static_cast<double>(a.runs * a.replicates);
  if (used.error.df > 0 && used.error.ms > 0) {
    double value = 0, df_used = 0;
    for (const AnovaRow& row : used.factors) {
      const ColumnRange* cr =
          *std::find_if(assigned.begin(), assigned.end(),
                        [&row](const ColumnRange* c) { return c->factor == row.source; });
      value += cr->k[cr->optimal_level];
      df_used += row.df;
    }
    value -= (static_cast<double>(used.factors.size()) - 1) * a.grand_mean;
    const double n_e = n_total / (1 + df_used);
    a.optimum =
        Prediction{value, std::sqrt(f_critical(0.05, 1, used.error.df) * used.error.ms / n_e), n_e};
  }
  if (a.replicates > 1 && used.error.df > 0) {
    const double t95 = t_critical_two_sided(0.05, used.error.df);
    for (const ColumnRange* cr : assigned) {
      std::vector<double> half;
      for (std::size_t n : cr->n)
        half.push_back(t95 * std::sqrt(used.error.ms / static_cast<double>(n)));
      a.level_mean_half_width.push_back(half);
    }
  }
}

// Responses that fit the array: one row per run, the same number of replicates (>= 1) in each.
void check_responses(const AnalysisInput& in) {
  if (in.y.size() != in.array.runs()) {
    throw ConfigError("the responses have " + std::to_string(in.y.size()) + " runs, the array " +
                      std::to_string(in.array.runs()));
  }
  for (const auto& run : in.y) {
    if (run.size() != in.y.front().size() || run.empty()) {
      throw ConfigError("every run needs the same number of replicates");
    }
  }
}

}  // namespace

Analysis analyze(const AnalysisInput& in, const PoolRequest& pool) {
  check_responses(in);
  Analysis a;
  a.response_name = in.response_name;
  a.missing = in.missing;
  a.runs = in.array.runs();
  a.replicates = in.y.front().size();
  const ResponseSums sums = response_sums(in.y, static_cast<double>(a.replicates));
  a.grand_mean = sums.total / static_cast<double>(a.runs * a.replicates);
  for (std::size_t c = 0; c < in.array.columns(); ++c)
    a.ranges.push_back(column_range(in, c, a.grand_mean));
  std::vector<const ColumnRange*> assigned;
  for (const AnalysisFactor& f : in.factors) assigned.push_back(&a.ranges[f.column]);
  std::vector<std::size_t> order(in.factors.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t i, std::size_t j) { return assigned[i]->R > assigned[j]->R; });
  for (std::size_t i : order) a.rank.push_back(in.factors[i].name);
  a.unpooled = anova_table(a, assigned, sums, static_cast<double>(in.missing.size()));
  a.pooled = pooled_table(a.unpooled, pool, a.runs, a.replicates);
  optimum_and_intervals(a, assigned);
  return a;
}

StudyAnalysis analyze_study(AnalysisInput input, const PoolRequest& pool) {
  StudyAnalysis s;
  s.response = analyze(input, pool);
  if (s.response.replicates > 1) {
    AnalysisInput sn = input;
    sn.objective = Objective::larger;
    sn.response_name = "S/N (dB)";
    sn.missing.clear();
    sn.y.clear();
    for (const auto& run : input.y) sn.y.push_back({signal_to_noise(input.objective, run)});
    s.signal_to_noise = analyze(sn);
  }
  s.input = std::move(input);
  return s;
}

namespace {

bool parse_number(const std::string& text, double& value) {
  const std::size_t start = text.find_first_not_of(" \t\"");
  if (start == std::string::npos) return false;
  char* end = nullptr;
  value = std::strtod(text.c_str() + start, &end);
  return end != text.c_str() + start &&
         std::string(end).find_first_not_of(" \t\"\r") == std::string::npos && std::isfinite(value);
}

}  // namespace

namespace {

// One response row: its run (0-based) and the values of the other columns.
std::pair<std::size_t, std::vector<double>> response_row(const std::vector<std::string>& header,
                                                         std::size_t run_column,
                                                         const std::vector<std::string>& cells,
                                                         std::size_t runs, const std::string& at) {
  if (cells.size() != header.size()) {
    throw ConfigError(at + ": " + std::to_string(cells.size()) + " cells, the header has " +
                      std::to_string(header.size()));
  }
  double run_value = 0;
  if (!parse_number(cells[run_column], run_value) || run_value != std::floor(run_value) ||
      run_value < 1 || run_value > static_cast<double>(runs)) {
    throw ConfigError(at + ": run \"" + cells[run_column] + "\" is not a run number from 1 to " +
                      std::to_string(runs));
  }
  std::vector<double> values;
  for (std::size_t c = 0; c < cells.size(); ++c) {
    if (c == run_column) continue;
    double v = 0;
    if (!parse_number(cells[c], v)) {
      throw ConfigError(at + ": column " + header[c] + ": \"" + cells[c] + "\" is not a number");
    }
    values.push_back(v);
  }
  return {static_cast<std::size_t>(run_value) - 1, values};
}

bool blank(const std::vector<std::string>& cells) {
  return cells.size() == 1 && cells[0].find_first_not_of(" \t\r") == std::string::npos;
}

}  // namespace

std::vector<std::vector<double>> read_responses_csv(const std::string& path, std::size_t runs,
                                                    std::string* response_name) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path + ": cannot open the responses file");
  std::ostringstream text;
  text << in.rdbuf();
  std::vector<std::string> header;
  std::vector<std::optional<std::vector<double>>> y(runs);
  std::size_t run_column = 0;
  for (const CsvRecord& record : parse_csv(text.str(), path)) {
    if (blank(record.fields)) continue;
    const std::string at = path + ":" + std::to_string(record.line);
    if (header.empty()) {
      header = record.fields;
      const auto it = std::find(header.begin(), header.end(), "run");
      if (it == header.end()) throw ConfigError(at + ": the header needs a 'run' column");
      run_column = static_cast<std::size_t>(it - header.begin());
      if (header.size() < 2) throw ConfigError(at + ": the header names no response column");
      if (response_name) *response_name = header[run_column == 0 ? 1 : 0];
      continue;
    }
    auto [run, values] = response_row(header, run_column, record.fields, runs, at);
    if (y[run]) throw ConfigError(at + ": run " + std::to_string(run + 1) + " appears twice");
    y[run] = std::move(values);
  }
  if (header.empty()) throw ConfigError(path + ": the file is empty");
  std::vector<std::vector<double>> out;
  std::string missing;
  for (std::size_t r = 0; r < runs; ++r) {
    if (!y[r])
      missing += (missing.empty() ? "" : ", ") + std::to_string(r + 1);
    else
      out.push_back(*y[r]);
  }
  if (!missing.empty()) {
    throw ConfigError(path + ": runs " + missing + " are missing (the array has " +
                      std::to_string(runs) + " runs)");
  }
  return out;
}

}  // namespace repose::study
