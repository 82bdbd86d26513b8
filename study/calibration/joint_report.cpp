#include "study/calibration/joint_report.hpp"

#include <Eigen/Dense>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <functional>
#include <numbers>
#include <sstream>

#include "study/calibration/calibration_report.hpp"
#include "study/common/atomic_file.hpp"
#include "study/common/axis_ticks.hpp"
#include "study/common/csv.hpp"
#include "study/common/number_text.hpp"

namespace repose::study {

namespace {

std::string num(double v, int digits = 4) {
  return significant_digits_text(v, digits);
}

// A sentence: a capital first letter and a full stop.
std::string sentence_of(std::string text) {
  if (!text.empty()) text[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(text[0])));
  if (!text.empty() && text.back() != '.') text += '.';
  return text;
}

// evaluations.csv: one row per target and evaluated point.
std::string evaluations_csv(const CalibrationDef& c, const JointOutcome& o) {
  std::vector<std::string> head{"step"};
  for (const CalibrationParameter& p : c.parameters) head.push_back(p.name);
  for (const char* h : {"target", "test", "response", "n", "mean", "sd", "se", "failed"})
    head.emplace_back(h);
  std::string csv = csv_record(head) + "\n";
  for (const JointEvaluation& e : o.evaluations) {
    std::vector<std::string> row{std::to_string(e.step)};
    for (double v : e.values) row.push_back(toml_float_text(v));
    const CalibrationTarget& t = c.targets[e.target];
    row.insert(row.end(), {t.name, to_string(t.test), t.response, std::to_string(e.response.n),
                           num(e.response.mean, 6), num(e.response.sd, 4), num(e.response.se, 4),
                           std::to_string(e.failed)});
    csv += csv_record(row) + "\n";
  }
  return csv;
}

// solution_set.csv: the grid points consistent with every target at 95 %.
std::string solution_set_csv(const CalibrationDef& c, const JointOutcome& o) {
  std::vector<std::string> head;
  for (const CalibrationParameter& p : c.parameters) head.push_back(p.name);
  std::string csv = csv_record(head) + "\n";
  for (const std::vector<double>& x : o.solution.set) {
    std::vector<std::string> row;
    for (double v : x) row.push_back(num(v, 6));
    csv += csv_record(row) + "\n";
  }
  return csv;
}

std::vector<JointTarget> joint_targets(const CalibrationDef& c) {
  std::vector<JointTarget> t;
  for (const CalibrationTarget& target : c.targets)
    t.push_back({target.target.mean, target.target.se});
  return t;
}

// The plane's geometry (px) and the mapping of the two parameters onto it.
struct Plane {
  double x0 = 80, y0 = 50, w = 420, h = 360;
  double xlo, xhi, ylo, yhi;
  double X(double v) const { return x0 + w * (v - xlo) / (xhi - xlo); }
  double Y(double v) const { return y0 + h * (yhi - v) / (yhi - ylo); }
};

// The zero line of g over the plane by marching squares (n x n cells), as one SVG path.
std::string zero_line(const Plane& p, const std::function<double(double, double)>& g,
                      const std::string& style) {
  constexpr int n = 80;
  std::vector<double> v((n + 1) * (n + 1));
  auto a = [&](int i) { return p.xlo + (p.xhi - p.xlo) * i / n; };
  auto b = [&](int j) { return p.ylo + (p.yhi - p.ylo) * j / n; };
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j) v[i * (n + 1) + j] = g(a(i), b(j));
  std::ostringstream d;
  char pt[64];
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      // Corners counter-clockwise and the crossings on the four edges.
      const int ci[4] = {i, i + 1, i + 1, i}, cj[4] = {j, j, j + 1, j + 1};
      std::vector<std::pair<double, double>> cross;
      for (int e = 0; e < 4; ++e) {
        const int f = (e + 1) % 4;
        const double g0 = v[ci[e] * (n + 1) + cj[e]], g1 = v[ci[f] * (n + 1) + cj[f]];
        if ((g0 < 0) == (g1 < 0)) continue;
        const double w = g0 / (g0 - g1);
        cross.emplace_back(a(ci[e]) + w * (a(ci[f]) - a(ci[e])),
                           b(cj[e]) + w * (b(cj[f]) - b(cj[e])));
      }
      for (std::size_t k = 0; k + 1 < cross.size(); k += 2) {
        std::snprintf(pt, sizeof pt, "M%.1f %.1fL%.1f %.1f", p.X(cross[k].first),
                      p.Y(cross[k].second), p.X(cross[k + 1].first), p.Y(cross[k + 1].second));
        d << pt;
      }
    }
  }
  return "<path d=\"" + d.str() + "\" fill=\"none\" " + style + "/>\n";
}

const char* kColors[] = {"#1f4fa8", "#c0392b", "#27ae60"};

void draw_axes(std::ostringstream& s, const CalibrationDef& c, const Plane& p) {
  char t[256];
  std::snprintf(t, sizeof t,
                "<rect x=\"%.0f\" y=\"%.0f\" width=\"%.0f\" height=\"%.0f\" fill=\"none\" "
                "stroke=\"#333\"/>\n",
                p.x0, p.y0, p.w, p.h);
  s << t;
  const AxisTicks xt = ticks_within(p.xlo, p.xhi), yt = ticks_within(p.ylo, p.yhi);
  for (int k = 0; k < xt.count; ++k) {
    std::snprintf(t, sizeof t,
                  "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"#333\"/>\n"
                  "<text x=\"%.1f\" y=\"%.1f\" font-size=\"11\" text-anchor=\"middle\">%s</text>\n",
                  p.X(xt.value(k)), p.y0 + p.h, p.X(xt.value(k)), p.y0 + p.h + 4, p.X(xt.value(k)),
                  p.y0 + p.h + 16, xt.label(k).c_str());
    s << t;
  }
  for (int k = 0; k < yt.count; ++k) {
    std::snprintf(t, sizeof t,
                  "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"#333\"/>\n"
                  "<text x=\"%.1f\" y=\"%.1f\" font-size=\"11\" text-anchor=\"end\">%s</text>\n",
                  p.x0 - 4, p.Y(yt.value(k)), p.x0, p.Y(yt.value(k)), p.x0 - 6,
                  p.Y(yt.value(k)) + 4, yt.label(k).c_str());
    s << t;
  }
  std::snprintf(t, sizeof t,
                "<text x=\"%.1f\" y=\"%.1f\" font-size=\"13\" text-anchor=\"middle\">%s</text>\n"
                "<text x=\"20\" y=\"%.1f\" font-size=\"13\" text-anchor=\"middle\" "
                "transform=\"rotate(-90 20 %.1f)\">%s</text>\n",
                p.x0 + p.w / 2, p.y0 + p.h + 36, c.parameters[0].name.c_str(), p.y0 + p.h / 2,
                p.y0 + p.h / 2, c.parameters[1].name.c_str());
  s << t;
}

// Each target's line and band, the consistent set's outline, and the legend.
void draw_targets(std::ostringstream& s, const CalibrationDef& c, const JointOutcome& o,
                  const Plane& p) {
  const std::vector<JointTarget> targets = joint_targets(c);
  s << zero_line(
      p,
      [&](double a, double b) {
        return joint_chi2(o.surfaces, targets, {a, b}) - joint_chi2_limit(targets.size());
      },
      "stroke=\"#999\" stroke-width=\"3\" stroke-opacity=\"0.6\"");
  char t[320];
  for (std::size_t k = 0; k < c.targets.size() && k < 3; ++k) {
    const ResponseSurface& f = o.surfaces[k];
    const double T = targets[k].mean;
    auto band = [&](double sign) {
      return [&f, &targets, k, T, sign](double a, double b) {
        const double se = std::hypot(targets[k].se, f.value_se({a, b}));
        return f.value({a, b}) - T - sign * 1.96 * se;
      };
    };
    std::snprintf(t, sizeof t, "stroke=\"%s\" stroke-width=\"2\"", kColors[k]);
    s << zero_line(
        p,
        [&](double a, double b) {
          return f.value({a, b}) - T;
        },
        t);
    std::snprintf(t, sizeof t, "stroke=\"%s\" stroke-width=\"0.8\" stroke-opacity=\"0.7\"",
                  kColors[k]);
    s << zero_line(p, band(1), t) << zero_line(p, band(-1), t);
  }
}

// The legend, right of the plane.
void draw_legend(std::ostringstream& s, const CalibrationDef& c, const Plane& p) {
  char t[320];
  for (std::size_t k = 0; k < c.targets.size() && k < 3; ++k) {
    const double T = c.targets[k].target.mean;
    std::snprintf(t, sizeof t,
                  "<text x=\"%.0f\" y=\"%.0f\" font-size=\"12\" fill=\"%s\">%s = %s (thin: its "
                  "95 %% band)</text>\n",
                  p.x0 + p.w + 14, p.y0 + 14 + 18.0 * static_cast<double>(k), kColors[k],
                  c.targets[k].response.c_str(), num(T).c_str());
    s << t;
  }
  std::snprintf(t, sizeof t,
                "<text x=\"%.0f\" y=\"%.0f\" font-size=\"12\" fill=\"#777\">grey: consistent "
                "with all targets at 95 %%</text>\n"
                "<text x=\"%.0f\" y=\"%.0f\" font-size=\"12\">dots: the first grid; "
                "squares: later steps;</text>\n"
                "<text x=\"%.0f\" y=\"%.0f\" font-size=\"12\">cross: the solution, with "
                "its 95 %% ellipse</text>\n",
                p.x0 + p.w + 14, p.y0 + 14 + 18.0 * static_cast<double>(c.targets.size()),
                p.x0 + p.w + 14, p.y0 + 32 + 18.0 * static_cast<double>(c.targets.size()),
                p.x0 + p.w + 14, p.y0 + 50 + 18.0 * static_cast<double>(c.targets.size()));
  s << t;
}

// The evaluated points and the solution with its 95 % ellipse (chi^2_0.95(2) = 5.991).
void draw_points(std::ostringstream& s, const JointOutcome& o, const Plane& p) {
  char t[320];
  for (const JointEvaluation& e : o.evaluations) {
    if (e.target != 0) continue;
    if (e.step == 0) {
      std::snprintf(t, sizeof t, "<circle cx=\"%.1f\" cy=\"%.1f\" r=\"4\" fill=\"#333\"/>\n",
                    p.X(e.values[0]), p.Y(e.values[1]));
    } else {
      std::snprintf(t, sizeof t,
                    "<rect x=\"%.1f\" y=\"%.1f\" width=\"8\" height=\"8\" fill=\"#333\"/>"
                    "<text x=\"%.1f\" y=\"%.1f\" font-size=\"10\">%zu</text>\n",
                    p.X(e.values[0]) - 4, p.Y(e.values[1]) - 4, p.X(e.values[0]) + 6,
                    p.Y(e.values[1]) - 6, e.step);
    }
    s << t;
  }
  const JointSolution& j = o.solution;
  if (j.kind != JointKind::point) return;
  Eigen::Matrix2d C;
  C << j.covariance[0], j.covariance[1], j.covariance[2], j.covariance[3];
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(C);
  std::ostringstream d;
  for (int k = 0; k <= 72; ++k) {
    const double phi = 2 * std::numbers::pi * k / 72;
    const Eigen::Vector2d u(std::cos(phi) * std::sqrt(5.991 * std::max(0.0, eig.eigenvalues()[0])),
                            std::sin(phi) * std::sqrt(5.991 * std::max(0.0, eig.eigenvalues()[1])));
    const Eigen::Vector2d x = Eigen::Vector2d(j.x[0], j.x[1]) + eig.eigenvectors() * u;
    std::snprintf(t, sizeof t, "%s%.1f %.1f", k ? "L" : "M", p.X(x[0]), p.Y(x[1]));
    d << t;
  }
  s << "<path d=\"" << d.str() << "\" fill=\"#000\" fill-opacity=\"0.08\" stroke=\"#000\"/>\n";
  std::snprintf(t, sizeof t,
                "<path d=\"M%.1f %.1fl12 12M%.1f %.1fl-12 12\" stroke=\"#000\" "
                "stroke-width=\"2.5\"/>\n",
                p.X(j.x[0]) - 6, p.Y(j.x[1]) - 6, p.X(j.x[0]) + 6, p.Y(j.x[1]) - 6);
  s << t;
}

// The answer in words: the point with its standard uncertainties and correlation, or the set.
std::string answer_text(const CalibrationDef& c, const JointOutcome& o) {
  const JointSolution& j = o.solution;
  std::string text;
  if (o.status == JointStatus::converged || o.status == JointStatus::not_verified) {
    for (std::size_t i = 0; i < c.parameters.size(); ++i) {
      text +=
          (i ? "; " : "") + c.parameters[i].name + " = " + num(j.x[i]) + " +- " + num(j.x_se[i], 2);
    }
    text += " (standard uncertainties";
    if (c.parameters.size() == 2) {
      const double r = j.covariance[1] / (j.x_se[0] * j.x_se[1]);
      text += "; correlation " + decimals_text(r, 2);
    }
    text += "). " + sentence_of(j.reason) + " ";
    text += o.status == JointStatus::converged
                ? "At the last evaluated candidate every target was met within its tolerance or "
                  "its 95 % noise, so calibrated.toml was written."
                : "The evaluations ran out (calibration.max_evaluations) before a candidate met "
                  "every target: the point is the fit's, not verified; no calibrated.toml was "
                  "written.";
    return text + "\n";
  }
  text = sentence_of(j.reason) + " ";
  if (!j.set.empty()) {
    text += "Values consistent with every target at 95 % (solution_set.csv, grey in joint.svg):";
    for (std::size_t i = 0; i < c.parameters.size(); ++i) {
      text += (i ? "," : "") + std::string(" ") + c.parameters[i].name + " " + num(j.set_lo[i], 3) +
              " to " + num(j.set_hi[i], 3);
    }
    text +=
        ". More replicates narrow the set; a target that responds differently to the "
        "parameters (another test) separates them.";
  }
  return text + " No calibrated.toml was written.\n";
}

std::string targets_table(const CalibrationDef& c) {
  std::string t =
      "| target | test | response | value | sd | n | se |\n|---|---|---|---|---|---|---|\n";
  for (const CalibrationTarget& x : c.targets) {
    t += "| " + x.name + " | " + to_string(x.test) + " | `" + x.response + "` | " +
         num(x.target.mean) + " | " + num(x.target.sd, 3) + " | " + std::to_string(x.target.n) +
         " | " + num(x.target.se, 3) + " |\n";
  }
  return t;
}

std::string steps_table(const CalibrationDef& c, const JointOutcome& o) {
  std::string t =
      "| step | solution of the fit | independence | kind | fits |\n|---|---|---|---|---|\n";
  for (std::size_t k = 0; k < o.steps.size(); ++k) {
    const JointSolution& j = o.steps[k].solution;
    std::string at = "-";
    if (!j.x.empty()) {
      at.clear();
      for (std::size_t i = 0; i < c.parameters.size(); ++i)
        at += (i ? ", " : "") + c.parameters[i].name + " " + num(j.x[i]);
    }
    std::string fits;
    for (std::size_t i = 0; i < o.steps[k].surfaces.size(); ++i)
      fits += (i ? "; " : "") + c.targets[i].name + ": " + o.steps[k].surfaces[i];
    t += "| " + std::to_string(k) + " | " + at + " | " + decimals_text(j.independence, 3) + " | " +
         to_string(j.kind) + " | " + fits + " |\n";
  }
  return t;
}

std::string evaluations_table(const CalibrationDef& c, const JointOutcome& o) {
  std::string t = "| step |";
  for (const CalibrationParameter& p : c.parameters) t += " " + p.name + " |";
  t += " target | mean | sd | n |\n|---|";
  for (std::size_t i = 0; i < c.parameters.size(); ++i) t += "---|";
  t += "---|---|---|---|\n";
  for (const JointEvaluation& e : o.evaluations) {
    t += "| " + std::to_string(e.step) + " |";
    for (double v : e.values) t += " " + num(v) + " |";
    t += " " + c.targets[e.target].name + " | " + num(e.response.mean) + " | " +
         num(e.response.sd, 3) + " | " + std::to_string(e.response.n) + " |\n";
  }
  return t;
}

}  // namespace

std::string joint_svg(const CalibrationDef& c, const JointOutcome& o) {
  Plane p;
  p.xlo = c.parameters[0].min;
  p.xhi = c.parameters[0].max;
  p.ylo = c.parameters[1].min;
  p.yhi = c.parameters[1].max;
  std::ostringstream s;
  s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"860\" height=\"460\" "
       "font-family=\"sans-serif\">\n<rect width=\"860\" height=\"460\" fill=\"white\"/>\n"
       "<text x=\"80\" y=\"28\" font-size=\"15\">Joint calibration "
    << c.name << ": the fitted responses at their targets (" << to_string(o.status) << ")</text>\n";
  char clip[200];
  std::snprintf(clip, sizeof clip,
                "<clipPath id=\"plane\"><rect x=\"%.0f\" y=\"%.0f\" width=\"%.0f\" "
                "height=\"%.0f\"/></clipPath>\n",
                p.x0, p.y0, p.w, p.h);
  s << clip;
  draw_axes(s, c, p);
  s << "<g clip-path=\"url(#plane)\">\n";
  draw_targets(s, c, o, p);
  draw_points(s, o, p);
  s << "</g>\n";
  draw_legend(s, c, p);
  s << "</svg>\n";
  return s.str();
}

void write_joint_report(const CalibrationDef& c, JointOutcome& o) {
  const std::string dir = o.out_dir + "/";
  write_file_atomically(dir + "evaluations.csv", evaluations_csv(c, o));
  write_file_atomically(dir + "solution_set.csv", solution_set_csv(c, o));
  if (c.parameters.size() == 2) write_file_atomically(dir + "joint.svg", joint_svg(c, o));
  o.conclusion = answer_text(c, o);
  char cost[200];
  std::snprintf(cost, sizeof cost,
                "Simulations: %zu (%zu replicates per point and test), %.0f s.\n", o.simulations,
                c.replicates, o.wall_time_s);
  std::string md = "# Joint calibration " + c.name + "\n\nBase configuration: `" + c.base_path +
                   "`.\n\n" + targets_table(c) + "\n";
  for (const CalibrationParameter& p : c.parameters)
    md += "- parameter " + p.name + " in [" + num(p.min) + ", " + num(p.max) + "]\n";
  md += "\n## Answer (" + std::string(to_string(o.status)) + ")\n\n" + o.conclusion + "\n" + cost +
        "\nMethod: a " + std::to_string(c.grid) +
        "-value grid per parameter, each target's response fitted as a quadratic by weighted "
        "least squares, the fitted responses solved for the targets, the solution evaluated and "
        "added to the fit until the targets are met (study/calibration/joint_calibration.hpp). "
        "Uncertainties: Cov = J^-1 S J^-T from the fitted sensitivities J and the targets' and "
        "fits' standard errors S. The paper calibrated friction and rolling resistance from the "
        "angle of repose alone (Tables 3 and 4), which one angle cannot fix: many pairs give the "
        "same angle.\n\n## Steps\n\n" +
        steps_table(c, o) + "\n## Evaluations\n\n" + evaluations_table(c, o);
  write_file_atomically(dir + "calibration.md", md);
  o.calibrated_written = o.status == JointStatus::converged;
  if (o.calibrated_written) {
    write_file_atomically(
        dir + "calibrated.toml",
        calibrated_toml(c, o.solution.x,
                        "# Calibrated by repose calibrate " + c.path +
                            " (joint: " + std::to_string(c.targets.size()) + " targets)"));
  }
}

}  // namespace repose::study
