// The analysis written out: range.csv, anova.csv, report.md (Tables 8 and 9 of the paper, done
// right, and sentences from the numbers) and main_effects.svg.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "study/analysis/analysis.hpp"
#include "study/common/atomic_file.hpp"
#include "study/common/axis_ticks.hpp"
#include "study/common/csv.hpp"
#include "study/common/number_text.hpp"

namespace repose::study {

namespace {

// The report's numbers: 6 significant digits unless said otherwise (common/number_text.hpp).
std::string g(double v, int digits = 6) {
  return significant_digits_text(v, digits);
}
std::string fixed(double v, int decimals) {
  return decimals_text(v, decimals);
}

// The error row used by the F tests is shown apart when it is not one of the two terms itself.
bool shows_error_row(const AnovaTable& t) {
  return !t.pooled.empty() || (t.empty_error.df > 0 && t.pure_error.df > 0);
}

// The rows of a table as printed: effects, the error terms that have degrees of freedom (the
// empty columns' once, with 0 df, when neither has any), the F tests' error, the total.
std::vector<const AnovaRow*> printed_rows(const AnovaTable& t) {
  std::vector<const AnovaRow*> rows;
  for (const AnovaRow& r : t.factors) rows.push_back(&r);
  for (const AnovaRow& r : t.interactions) rows.push_back(&r);
  if (t.empty_error.df > 0 || t.pure_error.df <= 0) rows.push_back(&t.empty_error);
  if (t.pure_error.df > 0) rows.push_back(&t.pure_error);
  if (shows_error_row(t)) rows.push_back(&t.error);
  rows.push_back(&t.total);
  return rows;
}

std::string anova_csv(const Analysis& a) {
  std::string out =
      "source,ss,df,ms,f,p,F_0.01,F_0.05,F_0.10,F_0.25,contribution_percent,share_percent,"
      "table\n";
  auto rows = [&out](const std::string& table, const AnovaTable& t) {
    for (const AnovaRow* row : printed_rows(t)) {
      const AnovaRow& r = *row;
      out += csv_field(r.source) + "," + g(r.ss, 10) + "," + g(r.df) + "," +
             (r.df > 0 ? g(r.ms, 10) : "") + "," + (r.f ? g(*r.f, 10) : "") + "," +
             (r.p ? g(*r.p, 10) : "") + ",";
      for (std::size_t k = 0; k < kAlphas.size(); ++k) {
        out += (r.critical ? g((*r.critical)[k], 10) : "") + ",";
      }
      out += (r.contribution_percent ? g(*r.contribution_percent, 6) : "") + "," +
             (r.share_percent ? g(*r.share_percent, 6) : "") + "," + table + "\n";
    }
  };
  rows("unpooled", a.unpooled);
  if (a.pooled) rows("pooled", *a.pooled);
  return out;
}

// Taguchi's pure contribution; a negative one means the row's mean square is below the error's.
std::string contribution_text(const AnovaRow& r) {
  if (!r.contribution_percent) return "-";
  if (*r.contribution_percent < 0) return "below the noise";
  return fixed(*r.contribution_percent, 1) + " %";
}

std::string anova_markdown(const AnovaTable& t) {
  std::string out =
      "| source | SS | df | MS | F | p | F_0.01 | F_0.05 | F_0.10 | F_0.25 | share | "
      "contribution |\n"
      "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  bool any_contribution = false;
  for (const AnovaRow* row : printed_rows(t)) {
    const AnovaRow& r = *row;
    any_contribution = any_contribution || r.contribution_percent.has_value();
    out += "| " + r.source + " | " + fixed(r.ss, 4) + " | " + g(r.df) + " | " +
           (r.df > 0 ? fixed(r.ms, 4) : "-") + " | " + (r.f ? fixed(*r.f, 2) : "-") + " | " +
           (r.p ? fixed(*r.p, 3) : "-") + " |";
    for (std::size_t k = 0; k < kAlphas.size(); ++k) {
      out += " " + (r.critical ? fixed((*r.critical)[k], 3) : std::string("-")) + " |";
    }
    out += " " + (r.share_percent ? fixed(*r.share_percent, 1) + " %" : std::string("-")) + " | " +
           contribution_text(r) + " |\n";
  }
  if (any_contribution) {
    out +=
        "\nshare = SS / SS_T; contribution = (SS - df MS_e) / SS_T, the share left once the part "
        "the error alone would give the row is taken away (Taguchi's pure contribution): "
        "\"below the noise\" where the row's mean square is smaller than the error's.\n";
  }
  return out;
}

// The significance of one effect in words.
std::string significance_sentence(const AnovaRow& r, const AnovaTable& t) {
  // The smallest alpha at which the row is significant, and the next one at which it is not.
  std::size_t k = 0;
  while (k < kAlphas.size() && !(*r.f > (*r.critical)[k])) ++k;
  const std::string df = "(" + g(r.df) + ", " + g(t.error.df) + ")";
  std::string level;
  if (k == kAlphas.size()) {
    level = "not significant even at alpha = 0.25 (F_0.25" + df + " = " +
            fixed((*r.critical)[3], 3) + ")";
  } else if (k == 0) {
    level = "significant at alpha = 0.01 (F_0.01" + df + " = " + fixed((*r.critical)[0], 3) + ")";
  } else {
    level = "significant at alpha = " + g(kAlphas[k]) + " but not at alpha = " + g(kAlphas[k - 1]) +
            " (F_" + fixed(kAlphas[k - 1], 2) + df + " = " + fixed((*r.critical)[k - 1], 3) + ")";
  }
  return "- " + r.source + ": F = " + fixed(*r.f, 2) + " on " + df + " df against " +
         t.error.source + ", p = " + fixed(*r.p, 3) + ": " + level + ".\n";
}

std::string significance_sentences(const AnovaTable& t) {
  if (!t.error_note.empty()) return t.error_note + "\n";
  std::string out;
  for (const auto* rows : {&t.factors, &t.interactions}) {
    for (const AnovaRow& r : *rows) {
      if (r.f) out += significance_sentence(r, t);
    }
  }
  return out;
}

std::string main_effects_svg(const std::vector<AnalysisFactor>& factors, const Analysis& a) {
  const std::size_t panels = factors.size();
  const double pw = 300, ph = 260, left = 70, top = 50;
  const double width = left + static_cast<double>(panels) * (pw + 40), height = top + ph + 90;
  double lo = 1e300, hi = -1e300;
  for (std::size_t f = 0; f < panels; ++f) {
    const ColumnRange& c = a.ranges[factors[f].column];
    for (std::size_t i = 0; i < c.k.size(); ++i) {
      const double h = a.level_mean_half_width.empty() ? 0 : a.level_mean_half_width[f][i];
      lo = std::min(lo, c.k[i] - h);
      hi = std::max(hi, c.k[i] + h);
    }
  }
  const double pad = 0.1 * std::max(hi - lo, 1e-9);
  const AxisTicks ticks = ticks_covering(lo - pad, hi + pad);
  lo = ticks.first;
  hi = ticks.last();
  const std::string unit =
      a.response_name.size() > 4 && a.response_name.substr(a.response_name.size() - 4) == "_deg"
          ? " (deg)"
          : "";
  std::ostringstream s;
  s << "<svg xmlns='http://www.w3.org/2000/svg' width='" << width << "' height='" << height
    << "' font-family='sans-serif'>\n<rect width='100%' height='100%' fill='white'/>\n"
    << "<text x='" << left << "' y='24' font-size='16'>Main effects: mean " << a.response_name
    << unit << " per level"
    << (a.level_mean_half_width.empty() ? "" : ", bars: 95 % confidence interval") << "</text>\n";
  for (std::size_t f = 0; f < panels; ++f) {
    const ColumnRange& c = a.ranges[factors[f].column];
    const double x0 = left + static_cast<double>(f) * (pw + 40);
    auto X = [&](std::size_t i) {
      return x0 + pw * (static_cast<double>(i) + 0.5) / static_cast<double>(c.k.size());
    };
    auto Y = [&](double v) { return top + ph * (hi - v) / (hi - lo); };
    s << "<rect x='" << x0 << "' y='" << top << "' width='" << pw << "' height='" << ph
      << "' fill='none' stroke='#888'/>\n";
    for (int t = 0; t < ticks.count; ++t) {
      const double v = ticks.value(t);
      s << "<line x1='" << x0 - 4 << "' y1='" << Y(v) << "' x2='" << x0 << "' y2='" << Y(v)
        << "' stroke='#888'/>\n<text x='" << x0 - 6 << "' y='" << Y(v) + 4
        << "' font-size='11' text-anchor='end'>" << ticks.label(t) << "</text>\n";
    }
    s << "<line x1='" << x0 << "' y1='" << Y(a.grand_mean) << "' x2='" << x0 + pw << "' y2='"
      << Y(a.grand_mean) << "' stroke='#aaa' stroke-dasharray='4 3'/>\n<polyline fill='none' "
      << "stroke='#1f4fa8' stroke-width='2' points='";
    for (std::size_t i = 0; i < c.k.size(); ++i) s << X(i) << "," << Y(c.k[i]) << " ";
    s << "'/>\n";
    for (std::size_t i = 0; i < c.k.size(); ++i) {
      if (!a.level_mean_half_width.empty()) {
        const double h = a.level_mean_half_width[f][i];
        s << "<line x1='" << X(i) << "' y1='" << Y(c.k[i] - h) << "' x2='" << X(i) << "' y2='"
          << Y(c.k[i] + h) << "' stroke='#1f4fa8'/>\n";
      }
      s << "<circle cx='" << X(i) << "' cy='" << Y(c.k[i]) << "' r='4' fill='#1f4fa8'/>\n"
        << "<text x='" << X(i) << "' y='" << top + ph + 18
        << "' font-size='12' text-anchor='middle'>" << factors[f].levels[i] << "</text>\n";
    }
    s << "<text x='" << x0 + pw / 2 << "' y='" << top + ph + 42
      << "' font-size='13' text-anchor='middle'>" << factors[f].name << ": " << factors[f].label
      << " (R = " << fixed(c.R, 3) << ")</text>\n";
  }
  s << "<text x='16' y='" << top + ph / 2 << "' font-size='13' transform='rotate(-90 16 "
    << top + ph / 2 << ")' text-anchor='middle'>" << a.response_name << unit << "</text>\n</svg>\n";
  return s.str();
}

// range.csv: K, k and R of every column, by level (a factor's levels by their labels).
std::string range_csv(const StudyAnalysis& sa) {
  std::string range = "column,factor,level,K,k,R\n";
  for (const ColumnRange& c : sa.response.ranges) {
    for (std::size_t i = 0; i < c.K.size(); ++i) {
      const AnalysisFactor* f = nullptr;
      for (const AnalysisFactor& fd : sa.input.factors) {
        if (fd.column == c.column) f = &fd;
      }
      range += std::to_string(c.column + 1) + "," + csv_field(c.factor) + "," +
               (f ? csv_field(f->levels[i]) : std::to_string(i + 1)) + "," + g(c.K[i], 10) + "," +
               g(c.k[i], 10) + "," + g(c.R, 10) + "\n";
    }
  }
  return range;
}

std::string missing_values_note(const Analysis& a) {
  if (a.missing.empty()) return "";
  std::ostringstream r;
  r << "\n**Missing values.** " << a.missing.size()
    << " job(s) had no result (failed or not run) and were replaced by the mean of their "
       "run's other replicates (`--missing run-mean`, the missing-value estimate that "
       "minimises the error sum of squares); the replicate error and the total have "
    << a.missing.size() << " degree(s) of freedom less. Estimated (run/replicate = value):";
  for (const MissingValue& m : a.missing)
    r << " " << m.run + 1 << "/" << m.replicate + 1 << " = " << fixed(m.estimate, 3) << ";";
  r << " see runs.csv for why each failed.\n";
  return r.str();
}

const AnalysisFactor* factor_named(const AnalysisInput& in, const std::string& name) {
  for (const AnalysisFactor& f : in.factors) {
    if (f.name == name) return &f;
  }
  return nullptr;
}

std::size_t most_levels(const std::vector<AnalysisFactor>& factors) {
  std::size_t most = 0;
  for (const AnalysisFactor& f : factors) most = std::max(most, f.levels.size());
  return most;
}

// The design with each run's responses, then K, k and R of the factors (Table 8).
std::string design_and_range_table(const StudyAnalysis& sa) {
  const AnalysisInput& in = sa.input;
  const Analysis& a = sa.response;
  std::ostringstream r;
  r << "\n## Design and range analysis\n\n| run |";
  for (const AnalysisFactor& f : in.factors) r << " " << f.name << " |";
  r << " " << a.response_name << " |\n|---|";
  for (std::size_t f = 0; f < in.factors.size(); ++f) r << "---|";
  r << "---|\n";
  for (std::size_t run = 0; run < a.runs; ++run) {
    r << "| " << run + 1 << " |";
    for (const AnalysisFactor& f : in.factors)
      r << " " << f.levels[static_cast<std::size_t>(in.array.rows[run][f.column] - 1)] << " |";
    std::string values;
    for (double v : in.y[run]) {
      if (!values.empty()) values += ", ";
      values += fixed(v, 2);
    }
    r << " " << values << " |\n";
  }
  for (const char* kind : {"K", "k"}) {
    for (std::size_t i = 0; i < most_levels(in.factors); ++i) {
      r << "| " << kind << "_" << i + 1 << " |";
      for (const AnalysisFactor& f : in.factors) {
        const ColumnRange& c = a.ranges[f.column];
        r << " " << (i < c.K.size() ? fixed(kind[0] == 'K' ? c.K[i] : c.k[i], 4) : "") << " |";
      }
      r << " |\n";
    }
  }
  r << "| R |";
  for (const AnalysisFactor& f : in.factors) r << " " << fixed(a.ranges[f.column].R, 4) << " |";
  r << " |\n\n";
  std::string empty;
  for (const ColumnRange& c : a.ranges) {
    if (c.factor.empty())
      empty += (empty.empty() ? "" : ", ") + std::to_string(c.column + 1) +
               " (R = " + fixed(c.R, 4) + ")";
  }
  r << (empty.empty() ? std::string("No empty columns.") : "Empty columns: " + empty + ".");
  r << "\n\nFactors by their range R = max k - min k, largest first: ";
  for (std::size_t i = 0; i < a.rank.size(); ++i) {
    const AnalysisFactor* f = factor_named(in, a.rank[i]);
    r << (i ? ", " : "") << a.rank[i] << " (R = " << fixed(a.ranges[f->column].R, 4) << ")";
  }
  r << ". Optimal levels (" << to_string(in.objective) << " is better):";
  for (const AnalysisFactor& f : in.factors)
    r << " " << f.name << " = " << f.levels[a.ranges[f.column].optimal_level] << ";";
  return r.str();
}

// Where the interaction rows come from, in a sentence each.
std::string interaction_notes(const StudyAnalysis& sa, bool full_factorial) {
  const Analysis& a = sa.response;
  std::string out;
  if (full_factorial && !a.ranges.empty()) {
    if (a.unpooled.interactions.empty()) {
      return "The factors form a full factorial, so the empty columns hold their interactions: the "
             "\"error (empty columns)\" term is the interaction, not pure error; with replicates "
             "(--replicates 2) it would be tested against the pure error.\n\n";
    }
    return "The factors form a full factorial, so the variation between runs that the factors "
           "leave (the empty columns) is their interaction: the row " +
           a.unpooled.interactions.front().source +
           ", tested against the pure error; it is pooled into the error only when asked (--pool "
           "\"" +
           a.unpooled.interactions.front().source + "\", or --pool-below-one when its F < 1).\n\n";
  }
  for (const AnovaRow& row : a.unpooled.interactions) {
    const std::size_t x = row.source.find(" x ");
    const AnalysisFactor* f1 = factor_named(sa.input, row.source.substr(0, x));
    const AnalysisFactor* f2 = factor_named(sa.input, row.source.substr(x + 3));
    if (!f1 || !f2) continue;
    out += "The interaction " + row.source + " of columns " + std::to_string(f1->column + 1) +
           " and " + std::to_string(f2->column + 1) +
           " is orthogonal to every column of the array, so its " + g(row.df) +
           " df are its own row, not error.\n\n";
  }
  return out;
}

// The best levels of some factors, "A = 60-80, B = uniform".
std::string best_levels(const StudyAnalysis& sa, const std::vector<std::string>& factors) {
  std::string out;
  for (const std::string& name : factors) {
    const AnalysisFactor* f = factor_named(sa.input, name);
    out += (out.empty() ? "" : ", ") + name + " = " +
           f->levels[sa.response.ranges[f->column].optimal_level];
  }
  return out;
}

// The prediction with its two intervals.
std::string prediction_lines(const Prediction& p, const std::string& response) {
  const std::string confidence = g(100 * (1 - p.alpha)) + " %";
  std::ostringstream r;
  r << "- CI_1, the " << confidence << " confidence interval of the mean " << response
    << (p.factors.empty() ? " (at any levels)" : " at these levels") << ": " << fixed(p.value, 3)
    << " +- " << fixed(p.mean_half_width, 3) << " [" << fixed(p.value - p.mean_half_width, 3)
    << ", " << fixed(p.value + p.mean_half_width, 3) << "] (n_eff = " << fixed(p.effective_n, 2)
    << ").\n- CI_2, the " << confidence << " prediction interval of "
    << (p.confirmation_runs == 1 ? "one confirmation run" : "the mean of ")
    << (p.confirmation_runs == 1 ? "" : std::to_string(p.confirmation_runs) + " confirmation runs")
    << " there: " << fixed(p.value, 3) << " +- " << fixed(p.confirmation_half_width, 3) << " ["
    << fixed(p.value - p.confirmation_half_width, 3) << ", "
    << fixed(p.value + p.confirmation_half_width, 3) << "] (r = " << p.confirmation_runs
    << "; --confirmation-runs).\n";
  return r.str();
}

// Which factors are significant, and the predictions at the optimum.
std::string optimum_section(const StudyAnalysis& sa) {
  const Analysis& a = sa.response;
  if (!a.optimum) return "";
  const AnovaTable& used = a.pooled ? *a.pooled : a.unpooled;
  std::ostringstream r;
  r << "\n### Prediction at the optimum\n\n";
  if (a.significant.empty()) {
    r << "No factor is significant at alpha = " << g(a.alpha) << " (against " << used.error.source
      << "): the prediction is the grand mean " << fixed(a.grand_mean, 3) << ".\n";
  } else {
    r << "Significant at alpha = " << g(a.alpha) << " (against " << used.error.source << "): ";
    for (std::size_t i = 0; i < a.significant.size(); ++i) r << (i ? ", " : "") << a.significant[i];
    r << ". Predicted " << a.response_name << " at their best levels ("
      << best_levels(sa, a.significant) << "), mu = T_bar + sum (k_best - T_bar):\n";
  }
  r << "\n" << prediction_lines(*a.optimum, a.response_name);
  for (const AnovaRow& row : used.interactions) {
    if (row.p && *row.p < a.alpha) {
      r << "\nThe interaction " << row.source << " is significant at alpha = " << g(a.alpha)
        << ": the effect of one factor depends on the level of the other, so this additive "
           "prediction can miss; compare the cell means.\n";
    }
  }
  const Prediction& all = *a.optimum_all_factors;
  if (all.factors.size() > a.significant.size()) {
    r << "\nFor comparison only, the prediction from every tested factor's best level, "
         "significant or not ("
      << best_levels(sa, all.factors) << "): " << fixed(all.value, 3) << ", CI_1 +- "
      << fixed(all.mean_half_width, 3) << ", CI_2 +- " << fixed(all.confirmation_half_width, 3)
      << " (n_eff = " << fixed(all.effective_n, 2) << ").\n";
  }
  r << "\nCI_1 says where the mean of many runs at these levels lies; CI_2, wider, where the mean "
       "of r new runs will fall (F_alpha(1, f_e) V_e (1 / n_eff + 1 / r) under the root).\n";
  return r.str();
}

std::string anova_section(const StudyAnalysis& sa, bool full_factorial) {
  const Analysis& a = sa.response;
  std::ostringstream r;
  r << "\n\n## ANOVA\n\n" << interaction_notes(sa, full_factorial);
  r << anova_markdown(a.unpooled) << "\n" << significance_sentences(a.unpooled);
  if (a.pooled) {
    r << "\n### Pooled: ";
    for (const std::string& p : a.pooled->pooled) r << p << " ";
    r << "into the error\n\n"
      << anova_markdown(*a.pooled) << "\n"
      << significance_sentences(*a.pooled);
  }
  r << optimum_section(sa);
  return r.str();
}

// With replicates: Taguchi's signal-to-noise ratio of each run, analysed the same way.
std::string signal_to_noise_section(const StudyAnalysis& sa) {
  if (!sa.signal_to_noise) return "";
  const std::vector<AnalysisFactor>& factors = sa.input.factors;
  const Analysis& s = *sa.signal_to_noise;
  std::ostringstream r;
  r << "\n## Signal-to-noise ratio (" << to_string(sa.input.objective)
    << "-the-better, dB; larger is better)\n\n| | ";
  for (const AnalysisFactor& f : factors) r << f.name << " | ";
  r << "\n|---|";
  for (std::size_t f = 0; f < factors.size(); ++f) r << "---|";
  r << "\n";
  for (std::size_t i = 0; i < most_levels(factors); ++i) {
    r << "| k_" << i + 1 << " |";
    for (const AnalysisFactor& f : factors) {
      const ColumnRange& c = s.ranges[f.column];
      r << " " << (i < c.k.size() ? fixed(c.k[i], 3) : "") << " |";
    }
    r << "\n";
  }
  r << "| R |";
  for (const AnalysisFactor& f : factors) r << " " << fixed(s.ranges[f.column].R, 3) << " |";
  r << "\n\nOptimal levels by S/N:";
  for (const AnalysisFactor& f : factors)
    r << " " << f.name << " = " << f.levels[s.ranges[f.column].optimal_level] << ";";
  r << "\n\n" << anova_markdown(s.unpooled) << "\n" << significance_sentences(s.unpooled);
  return r.str();
}

std::string level_means_section(const StudyAnalysis& sa) {
  const Analysis& a = sa.response;
  if (a.level_mean_half_width.empty()) return "";
  std::ostringstream r;
  r << "\n## Level means with 95 % confidence intervals\n\n";
  for (std::size_t f = 0; f < sa.input.factors.size(); ++f) {
    const AnalysisFactor& factor = sa.input.factors[f];
    const ColumnRange& c = a.ranges[factor.column];
    r << "- " << factor.name << ":";
    for (std::size_t i = 0; i < c.k.size(); ++i) {
      r << " " << factor.levels[i] << " " << fixed(c.k[i], 3) << " +- "
        << fixed(a.level_mean_half_width[f][i], 3) << ";";
    }
    r << "\n";
  }
  return r.str();
}

}  // namespace

std::string console_summary(const StudyAnalysis& sa) {
  const Analysis& a = sa.response;
  std::string out = "Range analysis of " + a.response_name + " (" + std::to_string(a.runs) +
                    " runs x " + std::to_string(a.replicates) + "):";
  for (const AnalysisFactor& f : sa.input.factors) {
    const ColumnRange& c = a.ranges[f.column];
    out += " R_" + f.name + " = " + fixed(c.R, 4) + " (best " + f.levels[c.optimal_level] + ");";
  }
  out += " rank:";
  for (const std::string& r : a.rank) out += " " + r;
  out += "\n";
  const AnovaTable& t = a.pooled ? *a.pooled : a.unpooled;
  if (!t.error_note.empty()) return out + t.error_note + "\n";
  for (const auto* rows : {&t.factors, &t.interactions}) {
    for (const AnovaRow& r : *rows) {
      if (r.f)
        out += "  " + r.source + ": F = " + fixed(*r.f, 2) + ", p = " + fixed(*r.p, 3) + " (" +
               t.error.source + ", " + g(t.error.df) + " df)\n";
    }
  }
  if (a.optimum) {
    out += "  significant at alpha = " + g(a.alpha) + ":";
    for (const std::string& f : a.significant) out += " " + f;
    if (a.significant.empty()) out += " none";
    const Prediction& p = *a.optimum;
    out += "; predicted " + a.response_name + " " + fixed(p.value, 3) + ", CI_1 +- " +
           fixed(p.mean_half_width, 3) + ", CI_2 (r = " + std::to_string(p.confirmation_runs) +
           ") +- " + fixed(p.confirmation_half_width, 3) + "\n";
  }
  return out;
}

void write_analysis(const StudyAnalysis& sa, const ReportHeading& heading, const std::string& dir) {
  const Analysis& a = sa.response;
  std::filesystem::create_directories(dir);
  write_file_atomically(dir + "/range.csv", range_csv(sa));
  write_file_atomically(dir + "/anova.csv", anova_csv(a));
  std::ostringstream r;
  r << "# Analysis of study " << heading.study_name << "\n\n"
    << heading.plan << "\nResponse: `" << a.response_name
    << "`, objective: " << to_string(sa.input.objective) << " is better; " << a.runs << " runs x "
    << a.replicates << " replicate(s).\n";
  for (const std::string& note : heading.notes) r << "\n" << note << "\n";
  r << missing_values_note(a) << design_and_range_table(sa)
    << anova_section(sa, heading.full_factorial) << signal_to_noise_section(sa)
    << level_means_section(sa);
  write_file_atomically(dir + "/report.md", r.str());
  write_file_atomically(dir + "/main_effects.svg", main_effects_svg(sa.input.factors, a));
}

}  // namespace repose::study
