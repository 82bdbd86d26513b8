// The analysis written out: range.csv, anova.csv, report.md (Tables 8 and 9 of the paper, done
// right, and sentences from the numbers) and main_effects.svg.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "study/analysis/analysis.hpp"
#include "study/common/atomic_file.hpp"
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

std::string anova_csv(const Analysis& a) {
  std::string out = "source,ss,df,ms,f,p,F_0.01,F_0.05,F_0.10,F_0.25,contribution_percent,table\n";
  auto rows = [&out](const std::string& table, const AnovaTable& t) {
    auto line = [&](const AnovaRow& r) {
      out += csv_field(r.source) + "," + g(r.ss, 10) + "," + g(r.df) + "," +
             (r.df > 0 ? g(r.ms, 10) : "") + "," + (r.f ? g(*r.f, 10) : "") + "," +
             (r.p ? g(*r.p, 10) : "") + ",";
      for (std::size_t k = 0; k < kAlphas.size(); ++k) {
        out += (r.critical ? g((*r.critical)[k], 10) : "") + ",";
      }
      out += (r.contribution_percent ? g(*r.contribution_percent, 6) : "") + "," + table + "\n";
    };
    for (const AnovaRow& r : t.factors) line(r);
    line(t.empty_error);
    line(t.pure_error);
    if (shows_error_row(t)) line(t.error);
    line(t.total);
  };
  rows("unpooled", a.unpooled);
  if (a.pooled) rows("pooled", *a.pooled);
  return out;
}

std::string anova_markdown(const AnovaTable& t) {
  std::string out =
      "| source | SS | df | MS | F | p | F_0.01 | F_0.05 | F_0.10 | F_0.25 | contribution |\n"
      "|---|---|---|---|---|---|---|---|---|---|---|\n";
  auto line = [&out](const AnovaRow& r) {
    out += "| " + r.source + " | " + fixed(r.ss, 4) + " | " + g(r.df) + " | " +
           (r.df > 0 ? fixed(r.ms, 4) : "-") + " | " + (r.f ? fixed(*r.f, 2) : "-") + " | " +
           (r.p ? fixed(*r.p, 3) : "-") + " |";
    for (std::size_t k = 0; k < kAlphas.size(); ++k) {
      out += " " + (r.critical ? fixed((*r.critical)[k], 3) : std::string("-")) + " |";
    }
    out += " " +
           (r.contribution_percent ? fixed(*r.contribution_percent, 1) + " %" : std::string("-")) +
           " |\n";
  };
  for (const AnovaRow& r : t.factors) line(r);
  line(t.empty_error);
  line(t.pure_error);
  if (shows_error_row(t)) line(t.error);
  line(t.total);
  return out;
}

std::string significance_sentences(const AnovaTable& t) {
  if (!t.error_note.empty()) return t.error_note + "\n";
  std::string out;
  for (const AnovaRow& r : t.factors) {
    if (!r.f) continue;
    // The smallest alpha at which the factor is significant, and the next one at which it is not.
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
      level = "significant at alpha = " + g(kAlphas[k]) +
              " but not at alpha = " + g(kAlphas[k - 1]) + " (F_" + fixed(kAlphas[k - 1], 2) + df +
              " = " + fixed((*r.critical)[k - 1], 3) + ")";
    }
    out += "- " + r.source + ": F = " + fixed(*r.f, 2) + " on " + df + " df against " +
           t.error.source + ", p = " + fixed(*r.p, 3) + ": " + level + ".\n";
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
  lo -= pad;
  hi += pad;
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
    for (int t = 0; t <= 4; ++t) {
      const double v = lo + (hi - lo) * t / 4;
      s << "<text x='" << x0 - 6 << "' y='" << Y(v) + 4 << "' font-size='11' text-anchor='end'>"
        << fixed(v, 2) << "</text>\n";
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
  r << " |\n\nEmpty columns:";
  for (const ColumnRange& c : a.ranges) {
    if (c.factor.empty()) r << " " << c.column + 1 << " (R = " << fixed(c.R, 4) << ")";
  }
  r << ".\n\nRanking by R: ";
  for (std::size_t i = 0; i < a.rank.size(); ++i) r << (i ? " > " : "") << a.rank[i];
  r << ". Optimal levels (" << to_string(in.objective) << " is better):";
  for (const AnalysisFactor& f : in.factors)
    r << " " << f.name << " = " << f.levels[a.ranges[f.column].optimal_level] << ";";
  return r.str();
}

std::string anova_section(const Analysis& a, bool full_factorial) {
  std::ostringstream r;
  r << "\n\n## ANOVA\n\n";
  if (full_factorial && !a.ranges.empty()) {
    r << "The factors form a full factorial, so the empty columns hold their interactions: the "
         "\"error (empty columns)\" term is the interaction, not pure error.\n\n";
  }
  r << anova_markdown(a.unpooled) << "\n" << significance_sentences(a.unpooled);
  if (a.pooled) {
    r << "\n### Pooled: ";
    for (const std::string& p : a.pooled->pooled) r << p << " ";
    r << "into the error\n\n"
      << anova_markdown(*a.pooled) << "\n"
      << significance_sentences(*a.pooled);
  }
  if (a.optimum) {
    r << "\nPredicted " << a.response_name
      << " at the optimal levels: " << fixed(a.optimum->value, 3) << " +- "
      << fixed(a.optimum->half_width, 3) << " (95 %, n_e = " << fixed(a.optimum->effective_n, 2)
      << ", against " << (a.pooled ? a.pooled->error.source : a.unpooled.error.source) << ").\n";
  }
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
  for (const AnovaRow& r : t.factors) {
    if (r.f)
      out += "  " + r.source + ": F = " + fixed(*r.f, 2) + ", p = " + fixed(*r.p, 3) + " (" +
             t.error.source + ", " + g(t.error.df) + " df)\n";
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
    << a.replicates << " replicate(s).\n"
    << missing_values_note(a) << design_and_range_table(sa)
    << anova_section(a, heading.full_factorial) << signal_to_noise_section(sa)
    << level_means_section(sa);
  write_file_atomically(dir + "/report.md", r.str());
  write_file_atomically(dir + "/main_effects.svg", main_effects_svg(sa.input.factors, a));
}

}  // namespace repose::study
