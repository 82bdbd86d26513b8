#include "study/analysis/analysis.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numeric>
#include <sstream>

#include "study/common/atomic_file.hpp"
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

Analysis analyze(const StudyDesign& d, const std::vector<std::vector<double>>& y,
                 const std::string& response_name, const PoolRequest& pool,
                 const std::vector<MissingValue>& missing) {
  Analysis a;
  a.response_name = response_name;
  a.missing = missing;
  const auto estimated = static_cast<double>(missing.size());
  a.runs = d.array.runs();
  if (y.size() != a.runs) {
    throw ConfigError("the responses have " + std::to_string(y.size()) + " runs, the array " +
                      std::to_string(a.runs));
  }
  a.replicates = y.front().size();
  for (const auto& run : y) {
    if (run.size() != a.replicates || run.empty()) {
      throw ConfigError("every run needs the same number of replicates");
    }
  }
  const double r = static_cast<double>(a.replicates);
  const double n_total = static_cast<double>(a.runs) * r;
  double total = 0, squares = 0, between = 0;
  for (const auto& run : y) {
    const double s = std::accumulate(run.begin(), run.end(), 0.0);
    total += s;
    between += s * s / r;
    for (double v : run) squares += v * v;
  }
  const double cf = total * total / n_total;  // CF = T^2 / N
  a.grand_mean = total / n_total;

  // Range analysis of every column (eq. 17), K and k per level.
  for (std::size_t c = 0; c < d.array.columns(); ++c) {
    ColumnRange cr;
    cr.column = c;
    for (const FactorDef& f : d.factors) {
      if (f.column == c) cr.factor = f.name;
    }
    const auto levels = static_cast<std::size_t>(d.array.levels[c]);
    cr.K.assign(levels, 0);
    cr.n.assign(levels, 0);
    for (std::size_t run = 0; run < a.runs; ++run) {
      const auto level = static_cast<std::size_t>(d.array.rows[run][c] - 1);
      for (double v : y[run]) cr.K[level] += v;
      cr.n[level] += a.replicates;
    }
    for (std::size_t i = 0; i < levels; ++i) cr.k.push_back(cr.K[i] / static_cast<double>(cr.n[i]));
    const auto [lo, hi] = std::minmax_element(cr.k.begin(), cr.k.end());
    cr.R = *hi - *lo;
    if (d.objective == Objective::smaller) {
      cr.optimal_level = static_cast<std::size_t>(lo - cr.k.begin());
    } else if (d.objective == Objective::larger) {
      cr.optimal_level = static_cast<std::size_t>(hi - cr.k.begin());
    } else {
      // Nominal-the-best without a target: the level mean closest to the grand mean.
      std::size_t best = 0;
      for (std::size_t i = 1; i < levels; ++i) {
        if (std::abs(cr.k[i] - a.grand_mean) < std::abs(cr.k[best] - a.grand_mean)) best = i;
      }
      cr.optimal_level = best;
    }
    a.ranges.push_back(cr);
  }
  std::vector<const ColumnRange*> assigned;
  for (const FactorDef& f : d.factors) assigned.push_back(&a.ranges[f.column]);
  std::vector<std::size_t> order(d.factors.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t i, std::size_t j) { return assigned[i]->R > assigned[j]->R; });
  for (std::size_t i : order) a.rank.push_back(d.factors[i].name);

  // ANOVA (eq. 18, with the correct degrees of freedom).
  AnovaTable t;
  double factor_ss = 0, factor_df = 0;
  for (std::size_t f = 0; f < d.factors.size(); ++f) {
    const ColumnRange& cr = *assigned[f];
    double ss = -cf;
    for (std::size_t i = 0; i < cr.K.size(); ++i)
      ss += cr.K[i] * cr.K[i] / static_cast<double>(cr.n[i]);
    AnovaRow row;
    row.source = d.factors[f].name;
    row.ss = std::max(0.0, ss);
    row.df = static_cast<double>(cr.K.size() - 1);
    row.ms = row.ss / row.df;
    factor_ss += row.ss;
    factor_df += row.df;
    t.factors.push_back(row);
  }
  const double ss_runs = between - cf;
  t.empty_error = error_row("error (empty columns)", ss_runs - factor_ss,
                            static_cast<double>(a.runs - 1) - factor_df);
  // Each estimated value adds nothing to the replicate error and takes one degree of freedom.
  t.pure_error = error_row("error (replicates)", squares - between,
                           static_cast<double>(a.runs) * (r - 1) - estimated);
  // The F tests' error: both terms combined, named after the one there is if only one has df.
  const char* error_name = t.pure_error.df <= 0    ? "error (empty columns)"
                           : t.empty_error.df <= 0 ? "error (replicates)"
                                                   : "error (combined)";
  t.error =
      error_row(error_name, t.empty_error.ss + t.pure_error.ss, t.empty_error.df + t.pure_error.df);
  t.total = error_row("total", squares - cf, n_total - 1 - estimated);
  finish_table(t, a.runs, a.replicates);
  a.unpooled = t;

  // Pooling.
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
  if (!to_pool.empty()) {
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
    finish_table(p, a.runs, a.replicates);
    a.pooled = p;
  }

  // Predicted optimum (DOMAIN.md section 4) from the factors tested in the table used.
  const AnovaTable& used = a.pooled ? *a.pooled : a.unpooled;
  if (used.error.df > 0 && used.error.ms > 0) {
    double value = 0, df_used = 0;
    for (const AnovaRow& row : used.factors) {
      const auto f = static_cast<std::size_t>(
          std::find_if(d.factors.begin(), d.factors.end(),
                       [&row](const FactorDef& fd) { return fd.name == row.source; }) -
          d.factors.begin());
      value += assigned[f]->k[assigned[f]->optimal_level];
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
  return a;
}

namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream s(line);
  std::string cell;
  while (std::getline(s, cell, ',')) cells.push_back(cell);
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

bool parse_number(const std::string& text, double& value) {
  const std::size_t start = text.find_first_not_of(" \t\"");
  if (start == std::string::npos) return false;
  char* end = nullptr;
  value = std::strtod(text.c_str() + start, &end);
  return end != text.c_str() + start &&
         std::string(end).find_first_not_of(" \t\"\r") == std::string::npos && std::isfinite(value);
}

}  // namespace

std::vector<std::vector<double>> read_responses_csv(const std::string& path, std::size_t runs,
                                                    std::string* response_name) {
  std::ifstream in(path);
  if (!in) throw ConfigError(path + ": cannot open the responses file");
  std::string line;
  std::size_t line_number = 0;
  std::vector<std::string> header;
  std::vector<std::optional<std::vector<double>>> y(runs);
  std::size_t run_column = 0;
  while (std::getline(in, line)) {
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos) continue;
    const std::vector<std::string> cells = split(line);
    const std::string at = path + ":" + std::to_string(line_number);
    if (header.empty()) {
      header = cells;
      const auto it = std::find(header.begin(), header.end(), "run");
      if (it == header.end()) throw ConfigError(at + ": the header needs a 'run' column");
      run_column = static_cast<std::size_t>(it - header.begin());
      if (header.size() < 2) throw ConfigError(at + ": the header names no response column");
      if (response_name) *response_name = header[run_column == 0 ? 1 : 0];
      continue;
    }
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
    const auto run = static_cast<std::size_t>(run_value) - 1;
    if (y[run]) throw ConfigError(at + ": run " + std::to_string(run + 1) + " appears twice");
    std::vector<double> values;
    for (std::size_t c = 0; c < cells.size(); ++c) {
      if (c == run_column) continue;
      double v = 0;
      if (!parse_number(cells[c], v)) {
        throw ConfigError(at + ": column " + header[c] + ": \"" + cells[c] + "\" is not a number");
      }
      values.push_back(v);
    }
    y[run] = values;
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

std::vector<std::vector<double>> responses_from_runs_csv(const StudyDesign& d,
                                                         const std::string& path,
                                                         MissingPolicy policy,
                                                         std::vector<MissingValue>* missing) {
  std::ifstream in(path);
  if (!in) throw ConfigError(path + ": no results (run the study first)");
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> header = split(line);
  auto column = [&](const std::string& name) {
    const auto it = std::find(header.begin(), header.end(), name);
    if (it == header.end()) throw ConfigError(path + ": no column " + name);
    return static_cast<std::size_t>(it - header.begin());
  };
  const std::size_t run_c = column("run"), rep_c = column("replicate"), status_c = column("status"),
                    value_c = column(d.response);
  std::vector<std::vector<std::optional<double>>> y(
      d.array.runs(), std::vector<std::optional<double>>(d.replicates));
  std::vector<std::vector<bool>> seen(d.array.runs(), std::vector<bool>(d.replicates, false));
  std::size_t line_number = 1;
  while (std::getline(in, line)) {
    ++line_number;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const std::string at = path + ":" + std::to_string(line_number);
    // The response columns never hold quoted text; a quoted failure reason comes last.
    const std::vector<std::string> cells = split(line);
    if (cells.size() <= std::max({run_c, rep_c, status_c, value_c})) {
      throw ConfigError(at + ": " + std::to_string(cells.size()) + " cells, fewer than the " +
                        std::to_string(header.size()) + " columns of the header");
    }
    // A 1-based index within 1..count (fuzzing found an unchecked std::stoul here).
    auto index = [&at](const std::string& text, std::size_t count, const char* what) {
      double v = 0;
      if (!parse_number(text, v) || v != std::floor(v) || v < 1 || v > static_cast<double>(count)) {
        throw ConfigError(at + ": " + what + " '" + text + "' is not between 1 and " +
                          std::to_string(count) + " (the design's " + what + "s)");
      }
      return static_cast<std::size_t>(v) - 1;
    };
    const std::size_t run = index(cells[run_c], y.size(), "run");
    const std::size_t rep = index(cells[rep_c], d.replicates, "replicate");
    if (seen[run][rep]) {
      throw ConfigError(at + ": run " + cells[run_c] + ", replicate " + cells[rep_c] +
                        " is listed twice");
    }
    seen[run][rep] = true;
    double v = 0;
    if (cells[status_c] == "ok" && parse_number(cells[value_c], v)) y[run][rep] = v;
  }
  std::vector<std::vector<double>> out;
  std::string absent, hopeless;
  std::vector<MissingValue> estimated;
  for (std::size_t r = 0; r < y.size(); ++r) {
    std::vector<double> row;
    double sum = 0;
    std::size_t have = 0;
    for (const std::optional<double>& v : y[r]) {
      if (v) {
        sum += *v;
        ++have;
      }
    }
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

}  // namespace repose::study
