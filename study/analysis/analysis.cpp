#include "study/analysis/analysis.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numeric>
#include <set>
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

// The F test of an effect (factor or interaction) against the error (df_e, ms_e).
void test_effect(AnovaRow& row, double df_e, double ms_e, double ss_total) {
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
    row.contribution_percent = 100 * (row.ss - row.df * ms_e) / ss_total;
  }
}

// Fills the F tests, contributions and shares of `t` against t.error.
void finish_table(AnovaTable& t, std::size_t runs, std::size_t replicates) {
  const double df_e = t.error.df, ms_e = t.error.ms, ss_t = t.total.ss;
  for (AnovaRow& row : t.factors) test_effect(row, df_e, ms_e, ss_t);
  for (AnovaRow& row : t.interactions) test_effect(row, df_e, ms_e, ss_t);
  for (AnovaRow* row : {&t.empty_error, &t.pure_error, &t.error, &t.total})
    row->share_percent.reset();
  auto share = [ss_t](AnovaRow& row) {
    if (ss_t > 0) row.share_percent = 100 * row.ss / ss_t;
  };
  for (AnovaRow& row : t.factors) share(row);
  for (AnovaRow& row : t.interactions) share(row);
  for (AnovaRow* row : {&t.empty_error, &t.pure_error, &t.error, &t.total}) share(*row);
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

// Whether the assigned columns hold every combination of the factors' levels, each in one run
// (then the between-run variation the factors leave is their interaction).
bool is_full_factorial(const AnalysisInput& in) {
  std::size_t combinations = 1;
  for (const AnalysisFactor& f : in.factors)
    combinations *= static_cast<std::size_t>(in.array.levels[f.column]);
  std::set<std::vector<int>> seen;
  for (const std::vector<int>& row : in.array.rows) {
    std::vector<int> levels;
    for (const AnalysisFactor& f : in.factors) levels.push_back(row[f.column]);
    seen.insert(levels);
  }
  return in.factors.size() >= 2 && seen.size() == combinations && in.array.runs() == combinations;
}

// The cell (level of column i, level of column j) of each run, numbered from 0.
std::vector<std::size_t> cells_of(const OrthogonalArray& array, std::size_t i, std::size_t j) {
  std::vector<std::size_t> cell;
  for (const std::vector<int>& row : array.rows) {
    cell.push_back(static_cast<std::size_t>((row[i] - 1) * array.levels[j] + (row[j] - 1)));
  }
  return cell;
}

// Whether the interaction of columns i and j is orthogonal to every other column: each cell
// holds runs, and within each cell every other column shows its levels in the proportions of
// the whole array (L18's columns 1 and 2: three runs per cell, levels 1, 2, 3 once each).
bool interaction_stands_apart(const OrthogonalArray& array, std::size_t i, std::size_t j) {
  const std::vector<std::size_t> cell = cells_of(array, i, j);
  const auto cells = static_cast<std::size_t>(array.levels[i] * array.levels[j]);
  std::vector<std::size_t> in_cell(cells, 0);
  for (std::size_t c : cell) ++in_cell[c];
  if (std::count(in_cell.begin(), in_cell.end(), 0u) > 0) return false;
  for (std::size_t c = 0; c < array.columns(); ++c) {
    if (c == i || c == j) continue;
    const auto levels = static_cast<std::size_t>(array.levels[c]);
    std::vector<std::size_t> at_level(levels, 0), both(cells * levels, 0);
    for (std::size_t r = 0; r < array.runs(); ++r) {
      const auto l = static_cast<std::size_t>(array.rows[r][c] - 1);
      ++at_level[l];
      ++both[cell[r] * levels + l];
    }
    for (std::size_t k = 0; k < cells; ++k) {
      for (std::size_t l = 0; l < levels; ++l) {
        if (both[k * levels + l] * array.runs() != in_cell[k] * at_level[l]) return false;
      }
    }
  }
  return true;
}

// SS of the two-way table of columns i and j less CF: the two factors' SS plus their
// interaction's.
double two_way_ss(const AnalysisInput& in, std::size_t i, std::size_t j, double cf) {
  const std::vector<std::size_t> cell = cells_of(in.array, i, j);
  const auto cells = static_cast<std::size_t>(in.array.levels[i] * in.array.levels[j]);
  std::vector<double> total(cells, 0), n(cells, 0);
  for (std::size_t r = 0; r < in.y.size(); ++r) {
    for (double v : in.y[r]) total[cell[r]] += v;
    n[cell[r]] += static_cast<double>(in.y[r].size());
  }
  double ss = -cf;
  for (std::size_t k = 0; k < cells; ++k) ss += total[k] * total[k] / n[k];
  return ss;
}

AnovaRow effect_row(const std::string& name, double ss, double df) {
  AnovaRow row;
  row.source = name;
  row.ss = std::max(0.0, ss);
  row.df = df;
  row.ms = row.ss / df;
  return row;
}

// The interactions that get their own row (the file comment says when): ss_left and df_left are
// the between-run SS and df the factors leave; with `replicated` false a full factorial's
// interaction stays the error.
std::vector<AnovaRow> interaction_rows(const AnalysisInput& in, const std::vector<AnovaRow>& rows,
                                       double cf, double ss_left, double df_left, bool replicated) {
  std::vector<AnovaRow> out;
  if (is_full_factorial(in)) {
    if (!replicated || !(df_left > 0)) return out;
    std::string name;
    for (const AnalysisFactor& f : in.factors) name += (name.empty() ? "" : " x ") + f.name;
    if (in.factors.size() > 2) name = "interactions " + name;
    out.push_back(effect_row(name, ss_left, df_left));
    return out;
  }
  double hidden_df = static_cast<double>(in.array.runs()) - 1;
  for (int levels : in.array.levels) hidden_df -= levels - 1;
  for (std::size_t a = 0; a < in.factors.size(); ++a) {
    for (std::size_t b = a + 1; b < in.factors.size(); ++b) {
      const std::size_t i = std::min(in.factors[a].column, in.factors[b].column);
      const std::size_t j = std::max(in.factors[a].column, in.factors[b].column);
      const double df = (rows[a].df) * (rows[b].df);
      if (df > hidden_df || !interaction_stands_apart(in.array, i, j)) continue;
      hidden_df -= df;
      out.push_back(effect_row(in.factors[a].name + " x " + in.factors[b].name,
                               two_way_ss(in, i, j, cf) - rows[a].ss - rows[b].ss, df));
    }
  }
  return out;
}

// The ANOVA (eq. 18, with the correct degrees of freedom) of the factors' columns.
AnovaTable anova_table(const AnalysisInput& in, const Analysis& a,
                       const std::vector<const ColumnRange*>& assigned, const ResponseSums& sums,
                       double estimated) {
  const double r = static_cast<double>(a.replicates);
  const double n_total = static_cast<double>(a.runs) * r;
  const double cf = sums.total * sums.total / n_total;  // CF = T^2 / N
  AnovaTable t;
  double effect_ss = 0, effect_df = 0;
  for (const ColumnRange* cr : assigned) {
    double ss = -cf;
    for (std::size_t i = 0; i < cr->K.size(); ++i)
      ss += cr->K[i] * cr->K[i] / static_cast<double>(cr->n[i]);
    t.factors.push_back(effect_row(cr->factor, ss, static_cast<double>(cr->K.size() - 1)));
    effect_ss += t.factors.back().ss;
    effect_df += t.factors.back().df;
  }
  const double ss_runs = sums.between - cf;
  // Each estimated value adds nothing to the replicate error and takes one degree of freedom.
  t.pure_error = error_row("error (replicates)", sums.squares - sums.between,
                           static_cast<double>(a.runs) * (r - 1) - estimated);
  t.interactions =
      interaction_rows(in, t.factors, cf, ss_runs - effect_ss,
                       static_cast<double>(a.runs - 1) - effect_df, t.pure_error.df > 0);
  for (const AnovaRow& row : t.interactions) {
    effect_ss += row.ss;
    effect_df += row.df;
  }
  t.empty_error = error_row("error (empty columns)", ss_runs - effect_ss,
                            static_cast<double>(a.runs - 1) - effect_df);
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

// The table with the factors and interactions asked for (by name, or by F < 1) moved into the
// error; none when none is.
std::optional<AnovaTable> pooled_table(const AnovaTable& t, const PoolRequest& pool,
                                       std::size_t runs, std::size_t replicates) {
  std::vector<std::string> to_pool = pool.factors;
  auto named = [](const std::vector<AnovaRow>& rows, const std::string& name) {
    return std::any_of(rows.begin(), rows.end(),
                       [&name](const AnovaRow& row) { return row.source == name; });
  };
  for (const std::string& name : to_pool) {
    if (!named(t.factors, name) && !named(t.interactions, name)) {
      std::string known;
      for (const auto* rows : {&t.factors, &t.interactions})
        for (const AnovaRow& row : *rows) known += (known.empty() ? "" : ", ") + row.source;
      throw ConfigError("--pool: the design has no factor or interaction '" + name + "' (it has " +
                        known + ")");
    }
  }
  if (pool.f_below_one) {
    for (const auto* rows : {&t.factors, &t.interactions}) {
      for (const AnovaRow& row : *rows) {
        if (row.f && *row.f < 1 &&
            std::find(to_pool.begin(), to_pool.end(), row.source) == to_pool.end()) {
          to_pool.push_back(row.source);
        }
      }
    }
  }
  if (to_pool.empty()) return std::nullopt;
  AnovaTable p = t;
  p.factors.clear();
  p.interactions.clear();
  double ss = t.error.ss, df = t.error.df;
  auto sort = [&](const std::vector<AnovaRow>& rows, std::vector<AnovaRow>& kept) {
    for (const AnovaRow& row : rows) {
      if (std::find(to_pool.begin(), to_pool.end(), row.source) != to_pool.end()) {
        ss += row.ss;
        df += row.df;
        p.pooled.push_back(row.source);
      } else {
        kept.push_back(row);
      }
    }
  };
  sort(t.factors, p.factors);
  sort(t.interactions, p.interactions);
  std::string name = "error (pooled:";
  for (const std::string& s : p.pooled) name += " " + s;
  p.error = error_row(name + ")", ss, df);
  finish_table(p, runs, replicates);
  return p;
}

// The prediction at the best levels of `factors` (rows of `used`), against used's error.
Prediction predict(const Analysis& a, const std::vector<const ColumnRange*>& assigned,
                   const AnovaTable& used, const std::vector<std::string>& factors,
                   const PoolRequest& options) {
  Prediction p;
  p.factors = factors;
  p.value = a.grand_mean;
  double df_used = 0;
  for (const std::string& name : factors) {
    const ColumnRange* cr =
        *std::find_if(assigned.begin(), assigned.end(),
                      [&name](const ColumnRange* c) { return c->factor == name; });
    p.value += cr->k[cr->optimal_level] - a.grand_mean;
    df_used += static_cast<double>(cr->K.size() - 1);
  }
  p.effective_n = static_cast<double>(a.runs * a.replicates) / (1 + df_used);
  p.confirmation_runs = options.confirmation_runs;
  p.alpha = options.alpha;
  const double f = f_critical(options.alpha, 1, used.error.df);
  p.mean_half_width = std::sqrt(f * used.error.ms / p.effective_n);
  p.confirmation_half_width = std::sqrt(
      f * used.error.ms * (1 / p.effective_n + 1 / static_cast<double>(p.confirmation_runs)));
  return p;
}

// The significant factors and the predicted optimum (DOMAIN.md section 4) from the table used
// for F, and with replicates the confidence half-width of each level mean.
void optimum_and_intervals(Analysis& a, const std::vector<const ColumnRange*>& assigned,
                           const PoolRequest& options) {
  const AnovaTable& used = a.pooled ? *a.pooled : a.unpooled;
  a.alpha = options.alpha;
  if (used.error.df > 0 && used.error.ms > 0) {
    std::vector<std::string> tested;
    for (const AnovaRow& row : used.factors) {
      tested.push_back(row.source);
      if (row.p && *row.p < options.alpha) a.significant.push_back(row.source);
    }
    a.optimum = predict(a, assigned, used, a.significant, options);
    a.optimum_all_factors = predict(a, assigned, used, tested, options);
  }
  if (a.replicates > 1 && used.error.df > 0) {
    const double t = t_critical_two_sided(options.alpha, used.error.df);
    for (const ColumnRange* cr : assigned) {
      std::vector<double> half;
      for (std::size_t n : cr->n)
        half.push_back(t * std::sqrt(used.error.ms / static_cast<double>(n)));
      a.level_mean_half_width.push_back(half);
    }
  }
}

// The significance level and the number of confirmation runs make sense.
void check_options(const PoolRequest& options) {
  if (!(options.alpha > 0 && options.alpha < 1)) {
    throw ConfigError("--alpha must lie between 0 and 1, got " + std::to_string(options.alpha));
  }
  if (options.confirmation_runs < 1) {
    throw ConfigError("--confirmation-runs must be 1 or more");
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
  check_options(pool);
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
  a.unpooled = anova_table(in, a, assigned, sums, static_cast<double>(in.missing.size()));
  a.pooled = pooled_table(a.unpooled, pool, a.runs, a.replicates);
  optimum_and_intervals(a, assigned, pool);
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
    PoolRequest sn_options;
    sn_options.alpha = pool.alpha;
    sn_options.confirmation_runs = pool.confirmation_runs;
    s.signal_to_noise = analyze(sn, sn_options);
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
