#include "study/calibration/calibration_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "study/common/atomic_file.hpp"
#include "study/common/axis_ticks.hpp"
#include "study/common/csv.hpp"
#include "study/common/number_text.hpp"

namespace repose::study {

namespace {

std::string unit_of(const std::string& response) {
  return response.size() > 4 && response.substr(response.size() - 4) == "_deg" ? " (deg)" : "";
}

std::string target_sentence(const CalibrationDef& c) {
  std::string s = "Target: " + c.response + " = " + significant_digits_text(c.target.mean, 4);
  if (!c.measurements.empty()) {
    s += " (mean of " + std::to_string(c.target.n) + " measurements, sd " +
         significant_digits_text(c.target.sd, 3) + ", 95 % interval of the mean +- " +
         significant_digits_text(c.target.half_width, 3) + ")";
  } else if (c.target.sd > 0) {
    s += " (sd " + significant_digits_text(c.target.sd, 3) + ", n = " + std::to_string(c.target.n) +
         ")";
  }
  return s + ".\n";
}

struct Series {
  std::string label;
  std::vector<double> x, y, h;    // h: 95 % half-width
  std::vector<std::string> tags;  // text next to each point (evaluation order), may be empty
};

struct Panel {
  std::string x_label;
  std::vector<Series> series;
  std::vector<std::pair<double, double>> marks;  // (x, standard uncertainty) of answers
  std::vector<ValueInterval> sets;               // values consistent with the target (no point)
  bool band = true;                              // the target band
};

const char* kColors[] = {"#1f4fa8", "#c0392b", "#27ae60", "#8e44ad", "#d35400", "#16a085"};

// The plot's geometry (px): panels pw x ph, the first one `left` from the edge, below the title.
constexpr double kPanelWidth = 340, kPanelHeight = 260, kLeft = 70, kTop = 62;

// One panel's axes: the response range [lo, hi] shared by every panel (its ticks' range), the
// panel's parameter range [xlo, xhi] with round ticks inside, and where the panel begins (x0).
struct PanelAxes {
  double x0, xlo, xhi, lo, hi;
  AxisTicks yticks, xticks;
  double X(double v) const { return x0 + kPanelWidth * (v - xlo) / (xhi - xlo); }
  double Y(double v) const { return kTop + kPanelHeight * (hi - v) / (hi - lo); }
};

// The response axis of every panel: round ticks covering the target's mean +- sd and every
// point's 95 % bar, 8 % wider on each side.
AxisTicks response_ticks(const std::vector<Panel>& panels, const SampleStats& target) {
  double lo = target.mean - std::max(target.sd, 1e-9), hi = target.mean + std::max(target.sd, 1e-9);
  for (const Panel& p : panels) {
    for (const Series& s : p.series) {
      for (std::size_t i = 0; i < s.y.size(); ++i) {
        lo = std::min(lo, s.y[i] - s.h[i]);
        hi = std::max(hi, s.y[i] + s.h[i]);
      }
    }
  }
  const double pad = 0.08 * (hi - lo);
  return ticks_covering(lo - pad, hi + pad);
}

// Panel k's axes: its parameter values, 6 % wider on each side (a unit wide about a lone value).
PanelAxes panel_axes(const Panel& p, std::size_t k, const AxisTicks& response) {
  double xlo = 1e300, xhi = -1e300;
  for (const Series& se : p.series) {
    for (double x : se.x) {
      xlo = std::min(xlo, x);
      xhi = std::max(xhi, x);
    }
  }
  if (!(xhi > xlo)) {
    xlo -= 0.5;
    xhi += 0.5;
  }
  const double xpad = 0.06 * (xhi - xlo);
  return {kLeft + static_cast<double>(k) * (kPanelWidth + 60),
          xlo - xpad,
          xhi + xpad,
          response.first,
          response.last(),
          response,
          ticks_within(xlo - xpad, xhi + xpad)};
}

// The frame, the target band (mean +- sd) with its mean dashed, and round ticks on each axis.
void draw_frame(std::ostringstream& s, const Panel& p, const PanelAxes& a,
                const SampleStats& target) {
  const double pw = kPanelWidth, ph = kPanelHeight, top = kTop, x0 = a.x0;
  s << "<rect x='" << x0 << "' y='" << top << "' width='" << pw << "' height='" << ph
    << "' fill='none' stroke='#888'/>\n";
  if (p.band) {
    s << "<rect x='" << x0 << "' y='" << a.Y(target.mean + target.sd) << "' width='" << pw
      << "' height='" << a.Y(target.mean - target.sd) - a.Y(target.mean + target.sd)
      << "' fill='#f4d03f' fill-opacity='0.35'/>\n<line x1='" << x0 << "' y1='" << a.Y(target.mean)
      << "' x2='" << x0 + pw << "' y2='" << a.Y(target.mean)
      << "' stroke='#b7950b' stroke-dasharray='5 3'/>\n";
  }
  for (int t = 0; t < a.yticks.count; ++t) {
    const double v = a.yticks.value(t);
    s << "<line x1='" << x0 - 4 << "' y1='" << a.Y(v) << "' x2='" << x0 << "' y2='" << a.Y(v)
      << "' stroke='#888'/>\n<text x='" << x0 - 6 << "' y='" << a.Y(v) + 4
      << "' font-size='11' text-anchor='end'>" << a.yticks.label(t) << "</text>\n";
  }
  for (int t = 0; t < a.xticks.count; ++t) {
    const double v = a.xticks.value(t);
    s << "<line x1='" << a.X(v) << "' y1='" << top + ph << "' x2='" << a.X(v) << "' y2='"
      << top + ph + 4 << "' stroke='#888'/>\n<text x='" << a.X(v) << "' y='" << top + ph + 16
      << "' font-size='11' text-anchor='middle'>" << a.xticks.label(t) << "</text>\n";
  }
}

// Series j: its line in x order, 95 % bars, points, tags, and its label when the panel has more
// than one.
void draw_series(std::ostringstream& s, const Series& se, std::size_t j, bool legend,
                 const PanelAxes& a) {
  const char* color = kColors[j % 6];
  std::vector<std::size_t> order(se.x.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(),
            [&](std::size_t l, std::size_t r) { return se.x[l] < se.x[r]; });
  s << "<polyline fill='none' stroke='" << color << "' stroke-width='1.5' points='";
  for (std::size_t i : order) s << a.X(se.x[i]) << "," << a.Y(se.y[i]) << " ";
  s << "'/>\n";
  for (std::size_t i = 0; i < se.x.size(); ++i) {
    s << "<line x1='" << a.X(se.x[i]) << "' y1='" << a.Y(se.y[i] - se.h[i]) << "' x2='"
      << a.X(se.x[i]) << "' y2='" << a.Y(se.y[i] + se.h[i]) << "' stroke='" << color
      << "'/>\n<circle cx='" << a.X(se.x[i]) << "' cy='" << a.Y(se.y[i]) << "' r='3.5' fill='"
      << color << "'/>\n";
    if (i < se.tags.size()) {
      s << "<text x='" << a.X(se.x[i]) + 6 << "' y='" << a.Y(se.y[i]) - 6 << "' font-size='10'>"
        << se.tags[i] << "</text>\n";
    }
  }
  if (legend) {
    s << "<text x='" << a.x0 << "' y='" << kTop + kPanelHeight + 56 + 16.0 * static_cast<double>(j)
      << "' font-size='11' fill='" << color << "'>" << se.label << "</text>\n";
  }
}

// Answers: a vertical line at x with its +- u band; sets of consistent values, hatched green
// bands clipped to the panel.
void draw_marks(std::ostringstream& s, const Panel& p, const PanelAxes& a) {
  const double top = kTop, ph = kPanelHeight;
  for (const ValueInterval& v : p.sets) {
    const double x0 = std::max(a.X(v.lo), a.x0), x1 = std::min(a.X(v.hi), a.x0 + kPanelWidth);
    s << "<rect x='" << x0 << "' y='" << top << "' width='" << std::max(x1 - x0, 1.0)
      << "' height='" << ph << "' fill='#27ae60' fill-opacity='0.18'/>\n";
  }
  for (const auto& [x, u] : p.marks) {
    s << "<line x1='" << a.X(x) << "' y1='" << top << "' x2='" << a.X(x) << "' y2='" << top + ph
      << "' stroke='#2c3e50' stroke-width='1.5'/>\n<rect x='" << a.X(x - u) << "' y='" << top
      << "' width='" << a.X(x + u) - a.X(x - u) << "' height='" << ph
      << "' fill='#2c3e50' fill-opacity='0.12'/>\n";
  }
}

// Panels side by side: response against parameter, 95 % bars, the target's mean (dashed) and
// its mean +- sd band, answers as vertical lines with +- u.
std::string plot_svg(const std::string& title, const std::string& subtitle,
                     const std::string& y_label, const std::vector<Panel>& panels,
                     const SampleStats& target) {
  const double pw = kPanelWidth, ph = kPanelHeight, left = kLeft, top = kTop;
  const double width = std::max(660.0, left + static_cast<double>(panels.size()) * (pw + 60));
  const AxisTicks response = response_ticks(panels, target);
  std::size_t legend_rows = 0;
  for (const Panel& p : panels)
    legend_rows = std::max(legend_rows, p.series.size() > 1 ? p.series.size() : 0);
  const double height = top + ph + 60 + 16.0 * static_cast<double>(legend_rows);
  std::ostringstream s;
  s << "<svg xmlns='http://www.w3.org/2000/svg' width='" << width << "' height='" << height
    << "' font-family='sans-serif'>\n<rect width='100%' height='100%' fill='white'/>\n<text x='"
    << left << "' y='22' font-size='15'>" << title << "</text>\n<text x='" << left
    << "' y='42' font-size='11'>" << subtitle << "</text>\n";
  for (std::size_t k = 0; k < panels.size(); ++k) {
    const Panel& p = panels[k];
    const PanelAxes a = panel_axes(p, k, response);
    draw_frame(s, p, a, target);
    for (std::size_t j = 0; j < p.series.size(); ++j) {
      draw_series(s, p.series[j], j, p.series.size() > 1, a);
    }
    draw_marks(s, p, a);
    s << "<text x='" << a.x0 + pw / 2 << "' y='" << top + ph + 36
      << "' font-size='13' text-anchor='middle'>" << p.x_label << "</text>\n";
  }
  s << "<text x='16' y='" << top + ph / 2 << "' font-size='13' transform='rotate(-90 16 "
    << top + ph / 2 << ")' text-anchor='middle'>" << y_label << "</text>\n</svg>\n";
  return s.str();
}

std::string stats_row(const SampleStats& r) {
  return significant_digits_text(r.mean, 4) + " | " + significant_digits_text(r.sd, 3) + " | " +
         std::to_string(r.n) + " | +- " + significant_digits_text(r.half_width, 3);
}

std::string paper_comparison(const CalibrationDef& c, std::size_t simulations, bool automatic) {
  return "Simulations: " + std::to_string(simulations) + " (" + std::to_string(c.replicates) +
         (automatic ? " to " + std::to_string(c.max_replicates) : std::string()) +
         " replicates per value). The paper's sweeps (Tables 3 and 4) took 5 simulations per "
         "parameter, one per value, with no replicate and so no interval: the spread between "
         "seeds was not known.\n";
}

}  // namespace

std::string calibrated_toml(const CalibrationDef& c, const std::vector<double>& values,
                            const std::string& heading) {
  TestConfig config = c.base;
  for (std::size_t i = 0; i < c.parameters.size(); ++i) {
    for (const std::string& key : c.parameters[i].keys)
      apply_key(config, key, toml_float_text(values[i]), c.path + ": calibrated");
  }
  return to_toml(config, heading);
}

// sweep.csv: one row per point, the parameters' values, which was swept, the response's stats.
std::string sweep_csv(const CalibrationDef& c, const SweepOutcome& o) {
  std::string csv;
  for (const CalibrationParameter& p : c.parameters) csv += csv_field(p.name) + ",";
  csv += "swept,n,mean,sd,se,half_width_95,failed\n";
  for (const CalibrationPoint& p : o.points) {
    for (double v : p.values) csv += toml_float_text(v) + ",";
    csv += (p.swept ? c.parameters[*p.swept].name : std::string("grid")) + "," +
           std::to_string(p.response.n) + "," + significant_digits_text(p.response.mean, 10) + "," +
           significant_digits_text(p.response.sd, 10) + "," +
           significant_digits_text(p.response.se, 10) + "," +
           significant_digits_text(p.response.half_width, 10) + "," + std::to_string(p.failed) +
           "\n";
  }
  return csv;
}

// The Markdown table of the points; (base) marks a parameter held at its base value.
std::string sweep_table(const CalibrationDef& c, const SweepOutcome& o) {
  std::string md;
  md += "|";
  for (const CalibrationParameter& p : c.parameters) md += " " + p.name + " |";
  md += " mean | sd | n | 95 % CI |\n|";
  for (std::size_t i = 0; i < c.parameters.size(); ++i) md += "---|";
  md += "---|---|---|---|\n";
  for (const CalibrationPoint& p : o.points) {
    md += "|";
    for (std::size_t i = 0; i < p.values.size(); ++i) {
      const bool base_value = p.swept && *p.swept != i;
      md += " " + toml_float_text(p.values[i]) + (base_value ? " (base)" : "") + " |";
    }
    md += " " + stats_row(p.response) + " |\n";
  }
  return md;
}

// Text that starts a sentence: its first letter capitalised.
std::string sentence(std::string text) {
  if (!text.empty() && text[0] >= 'a' && text[0] <= 'z') text[0] = static_cast<char>(text[0] - 32);
  return text;
}

// The answer for one parameter in words: the point with its uncertainty and interval, or the
// set of consistent values with why it is not a point and what to do.
std::string answer_text(const std::string& name, const TargetSet& t) {
  if (t.is_point()) {
    return name + " = " + significant_digits_text(t.x, 4) + " +- " +
           significant_digits_text(t.u, 2) +
           " (standard uncertainty; the values consistent with the target at 95 % are " +
           intervals_text(t.intervals) +
           ", an interval that carries the uncertainty of the slope as well as of the means)";
  }
  return name + ": no single value (" + std::string(to_string(t.shape)) + "): " + t.description +
         ". " + sentence(t.advice);
}

// One parameter at a time: each parameter's set of consistent values (a point where it is one).
// With a single parameter and a point, `calibrated` gets the answer.
std::string one_at_a_time_conclusion(const CalibrationDef& c, const SweepOutcome& o,
                                     bool& write_calibrated, std::vector<double>& calibrated) {
  std::string conclusion;
  for (std::size_t i = 0; i < c.parameters.size(); ++i) {
    const TargetSet& t = o.sets[i];
    conclusion += "- " + answer_text(c.parameters[i].name, t) +
                  (t.is_point() && c.parameters.size() > 1
                       ? ", with the other parameters at their base values"
                       : "") +
                  ".\n";
    if (t.is_point() && c.parameters.size() == 1) {
      write_calibrated = true;
      calibrated = {t.x};
    }
  }
  if (c.parameters.size() == 1 && !write_calibrated) {
    conclusion += "\ncalibrated.toml is not written: the sweep does not fix a single value.\n";
  }
  if (c.parameters.size() > 1) {
    conclusion +=
        "\nEach value holds with the other parameters at their base values; together they are "
        "not a joint calibration (one response cannot fix two parameters). calibrated.toml is "
        "not written: calibrate one parameter automatically with the others fixed.\n";
  }
  return conclusion;
}

// A grid of several parameters: the iso-response line (iso_aor.csv), no single answer.
std::string grid_conclusion(const CalibrationDef& c, const SweepOutcome& o) {
  std::string conclusion;
  const CalibrationParameter& last = c.parameters.back();
  conclusion += std::to_string(c.parameters.size()) +
                " parameters and one response: the answer "
                "is not unique. Every combination on the iso-" +
                c.response + " line below reproduces the target; " + last.name +
                " is interpolated for each combination of the others (iso_aor.csv). "
                "calibrated.toml is not written: choose a point on the line with a second "
                "measurement (for example the shear test's friction) and fix it.\n\n";
  std::string iso;
  for (const CalibrationParameter& p : c.parameters) iso += csv_field(p.name) + ",";
  iso += last.name + "_se\n";
  conclusion += "|";
  for (const CalibrationParameter& p : c.parameters) conclusion += " " + p.name + " |";
  conclusion += " u |\n|";
  for (std::size_t i = 0; i <= c.parameters.size(); ++i) conclusion += "---|";
  conclusion += "\n";
  for (const Crossing& x : o.crossings) {
    conclusion += "|";
    for (double v : x.values) {
      conclusion += " " + significant_digits_text(v, 4) + " |";
      iso += toml_float_text(v) + ",";
    }
    conclusion += " " + significant_digits_text(x.x_se, 2) + " |\n";
    iso += significant_digits_text(x.x_se, 6) + "\n";
  }
  if (o.crossings.empty()) conclusion += "\nNo combination of the grid reaches the target.\n";
  write_file_atomically(o.out_dir + "/iso_aor.csv", iso);
  return conclusion;
}

// One panel per parameter swept alone; or one panel of the last parameter with a series for each
// combination of the others.
std::vector<Panel> sweep_panels(const CalibrationDef& c, const SweepOutcome& o,
                                bool one_dimensional) {
  std::vector<Panel> panels;
  if (one_dimensional) {
    for (std::size_t i = 0; i < c.parameters.size(); ++i) {
      Panel p;
      p.x_label = c.parameters[i].name;
      Series s;
      for (const CalibrationPoint& q : o.points) {
        if (q.swept != i) continue;
        s.x.push_back(q.values[i]);
        s.y.push_back(q.response.mean);
        s.h.push_back(q.response.half_width);
      }
      p.series.push_back(s);
      if (o.sets[i].is_point())
        p.marks.emplace_back(o.sets[i].x, o.sets[i].u);
      else
        p.sets = o.sets[i].intervals;
      panels.push_back(p);
    }
    return panels;
  }
  const std::size_t last = c.parameters.size() - 1, n = c.parameters[last].sweep.size();
  Panel p;
  p.x_label = c.parameters[last].name;
  for (std::size_t k = 0; k < o.points.size(); k += n) {
    Series s;
    for (std::size_t i = 0; i < last; ++i)
      s.label +=
          (i ? ", " : "") + c.parameters[i].name + " = " + toml_float_text(o.points[k].values[i]);
    for (std::size_t j = 0; j < n; ++j) {
      s.x.push_back(o.points[k + j].values[last]);
      s.y.push_back(o.points[k + j].response.mean);
      s.h.push_back(o.points[k + j].response.half_width);
    }
    p.series.push_back(s);
  }
  panels.push_back(p);
  return panels;
}

bool write_sweep_report(const CalibrationDef& c, SweepOutcome& o) {
  const std::string dir = o.out_dir;
  write_file_atomically(dir + "/sweep.csv", sweep_csv(c, o));

  const bool one_dimensional = c.sweep_mode == SweepMode::one_at_a_time || c.parameters.size() == 1;
  std::string md = "# Calibration " + c.name + ": sweep\n\n" + target_sentence(c) +
                   "Base configuration: `" + c.base_path + "`. " + std::to_string(c.replicates) +
                   " replicates per point with common seeds (study seed " + std::to_string(c.seed) +
                   "): replicate q packs the same way at every point.\n\n";
  md += sweep_table(c, o);
  md += "\n## Result\n\n";
  bool write_calibrated = false;
  std::vector<double> calibrated;
  const std::string conclusion = one_dimensional
                                     ? one_at_a_time_conclusion(c, o, write_calibrated, calibrated)
                                     : grid_conclusion(c, o);
  o.conclusion = conclusion;
  char wall[200];
  std::snprintf(wall, sizeof wall,
                "Wall time of this invocation: %.1f s (a resumed calibration reuses every finished "
                "simulation).\n",
                o.wall_time_s);
  md += conclusion + "\n" + paper_comparison(c, o.simulations, false) + wall;

  write_file_atomically(
      dir + "/sweep.svg",
      plot_svg("Calibration " + c.name + ": sweep",
               "mean " + c.response +
                   " (bars: 95 % CI), target mean (dashed) +- sd (band), "
                   "crossing +- u (grey), values consistent with the target (green)",
               c.response + unit_of(c.response), sweep_panels(c, o, one_dimensional), c.target));
  if (write_calibrated) {
    char heading[512];
    std::snprintf(heading, sizeof heading,
                  "# Calibrated by repose calibrate %s --sweep: %s = %s +- %.2g (standard "
                  "uncertainty),\n# interpolated at the target %s = %.4g. Use it as a design's "
                  "base.\n",
                  c.path.c_str(), c.parameters[0].name.c_str(),
                  toml_float_text(calibrated[0]).c_str(), o.sets[0].u, c.response.c_str(),
                  c.target.mean);
    write_file_atomically(dir + "/calibrated.toml", calibrated_toml(c, calibrated, heading));
    md += "\nWrote calibrated.toml (" + c.parameters[0].name + " = " +
          toml_float_text(calibrated[0]) + ").\n";
  }
  write_file_atomically(dir + "/calibration.md", md);
  return write_calibrated;
}

// evaluations.csv: one row per evaluation, in order: the value, the response's statistics.
std::string evaluations_csv(const CalibrationParameter& p, const NoisyRootResult& r) {
  std::string csv = "evaluation," + csv_field(p.name) + ",n,mean,sd,se,half_width_95\n";
  for (std::size_t i = 0; i < r.evaluations.size(); ++i) {
    const NoisyEvaluation& e = r.evaluations[i];
    csv += std::to_string(i + 1) + "," + toml_float_text(e.x) + "," + std::to_string(e.response.n) +
           "," + significant_digits_text(e.response.mean, 10) + "," +
           significant_digits_text(e.response.sd, 10) + "," +
           significant_digits_text(e.response.se, 10) + "," +
           significant_digits_text(e.response.half_width, 10) + "\n";
  }
  return csv;
}

// The automatic calibration's result: the point with its uncertainty, the set of consistent
// values with the advice, or the refusal.
std::string auto_result_text(const CalibrationDef& c, const NoisyRootResult& r) {
  const CalibrationParameter& p = c.parameters[0];
  if (r.status == NoisyRootStatus::out_of_range) {
    return "**Refused**: " + r.message + ". No calibrated.toml was written.\n\n";
  }
  std::string md = "Search: " + r.message + ".\n\n";
  if (!r.set.is_point()) {
    return md + "**No single value** (" + to_string(r.set.shape) + "): " + r.set.description + " " +
           p.name + ".\n\n" + sentence(r.set.advice) + ". No calibrated.toml was written.\n\n";
  }
  char text[768];
  std::snprintf(text, sizeof text,
                "**%s = %s +- %.2g** (standard uncertainty: the values consistent with the target "
                "at 95 %% are %s, an interval that carries the uncertainty of the slope as well as "
                "of the means). Slope over the evaluations %.4g +- %.2g (95 %%) per unit %s. ",
                p.name.c_str(), toml_float_text(r.x).c_str(), r.x_se,
                intervals_text(r.set.intervals).c_str(), r.set.trend.slope, r.set.trend.half_width,
                p.name.c_str());
  md += text;
  if (r.at_answer) {
    std::snprintf(text, sizeof text,
                  "Simulated %s there: %.4g, 95 %% interval +- %.3g (n = %zu), against the "
                  "target %.4g.\n\n",
                  c.response.c_str(), r.at_answer->response.mean, r.at_answer->response.half_width,
                  r.at_answer->response.n, c.target.mean);
    md += text;
  } else {
    md += "The value is where the interpolated means cross the target (not itself evaluated).\n\n";
  }
  return md;
}

bool write_auto_report(const CalibrationDef& c, const AutoOutcome& o) {
  const std::string dir = o.out_dir;
  const NoisyRootResult& r = o.root;
  const CalibrationParameter& p = c.parameters[0];
  write_file_atomically(dir + "/evaluations.csv", evaluations_csv(p, r));

  std::string md = "# Calibration " + c.name + ": automatic\n\n" + target_sentence(c) +
                   "Parameter: " + p.name + " (";
  for (std::size_t i = 0; i < p.keys.size(); ++i)
    md += (i ? ", " : "") + std::string("`") + p.keys[i] + "`";
  md += ") in [" + toml_float_text(p.min) + ", " + toml_float_text(p.max) +
        "]. Base configuration: `" + c.base_path + "`. " + std::to_string(c.replicates) +
        " replicates per value with common seeds (study seed " + std::to_string(c.seed) +
        ").\n\nMethod: safeguarded false position on replicate means (study/stats/noisy_root.hpp). "
        "Each value starts with " +
        std::to_string(c.replicates) + " replicates, doubled (up to " +
        std::to_string(c.max_replicates) +
        ") while the target lies inside its 95 % interval; converged when a mean is within " +
        significant_digits_text(c.tolerance, 3) +
        " of the target; noise-limited when the bracket's ends no longer differ "
        "significantly (paired by seed). The answer comes from every evaluation together "
        "(study/stats/target_set.hpp): the values at which the response interpolated between "
        "neighbouring evaluations is consistent with the target at 95 %; a point only when the "
        "slope over the evaluations is significant, the response turns nowhere and crosses the "
        "target once, and that set is one interval inside the range.\n\n| evaluation | " +
        p.name + " | mean | sd | n | 95 % CI |\n|---|---|---|---|---|---|\n";
  for (std::size_t i = 0; i < r.evaluations.size(); ++i) {
    md += "| " + std::to_string(i + 1) + " | " + toml_float_text(r.evaluations[i].x) + " | " +
          stats_row(r.evaluations[i].response) + " |\n";
  }
  md += "\n## Result\n\n";
  const bool ok = r.status != NoisyRootStatus::out_of_range && r.set.is_point();
  md += auto_result_text(c, r);
  char wall[200];
  std::snprintf(wall, sizeof wall,
                "Wall time of this invocation: %.1f s (a resumed calibration reuses every finished "
                "simulation).\n",
                o.wall_time_s);
  md += paper_comparison(c, r.simulations, true) + wall;

  Panel panel;
  panel.x_label = p.name;
  Series s;
  for (std::size_t i = 0; i < r.evaluations.size(); ++i) {
    s.x.push_back(r.evaluations[i].x);
    s.y.push_back(r.evaluations[i].response.mean);
    s.h.push_back(r.evaluations[i].response.half_width);
    s.tags.push_back(std::to_string(i + 1));
  }
  panel.series.push_back(s);
  if (ok)
    panel.marks.emplace_back(r.x, r.x_se);
  else
    panel.sets = r.set.intervals;
  write_file_atomically(dir + "/calibration.svg",
                        plot_svg("Calibration " + c.name + ": automatic",
                                 "evaluations numbered in order (bars: 95 % CI), target mean "
                                 "(dashed) +- sd (band), answer +- u (grey), values consistent "
                                 "with the target (green)",
                                 c.response + unit_of(c.response), {panel}, c.target));
  if (ok) {
    char heading[512];
    std::snprintf(heading, sizeof heading,
                  "# Calibrated by repose calibrate %s (%s): %s = %s +- %.2g (standard "
                  "uncertainty),\n# consistent with the target %s = %.4g at 95 %% over %s. Use it "
                  "as a design's base.\n",
                  c.path.c_str(), to_string(r.status), p.name.c_str(), toml_float_text(r.x).c_str(),
                  r.x_se, c.response.c_str(), c.target.mean,
                  intervals_text(r.set.intervals).c_str());
    write_file_atomically(dir + "/calibrated.toml", calibrated_toml(c, {r.x}, heading));
    md += "\nWrote calibrated.toml.\n";
  }
  write_file_atomically(dir + "/calibration.md", md);
  return ok;
}

}  // namespace repose::study
