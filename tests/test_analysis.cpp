// Range analysis and ANOVA: the paper's Table 8 (golden, with DOMAIN.md's corrections), random
// data on several arrays against an independent least-squares computation with Eigen, critical
// values against tables, and malformed response files.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <filesystem>
#include <fstream>
#include <random>

#include "study/analysis/analysis.hpp"
#include "study/runner/study_analysis.hpp"
#include "study/runner/study_directory.hpp"
#include "study/runner/study_runner.hpp"
#include "study/stats/f_distribution.hpp"

namespace repose::test {
namespace {

namespace fs = std::filesystem;

// The analysis of a design's responses (study/runner/study_analysis.hpp builds its input).
study::Analysis analyze(const study::StudyDesign& d, const std::vector<std::vector<double>>& y,
                        const std::string& response, const study::PoolRequest& pool = {},
                        const std::vector<study::MissingValue>& missing = {}) {
  return study::analyze(study::analysis_input(d, y, response, missing), pool);
}

// The report of a design's responses in dir.
void report(const study::StudyDesign& d, const std::vector<std::vector<double>>& y,
            const std::string& response, const study::PoolRequest& pool,
            const std::vector<study::MissingValue>& missing, const fs::path& dir) {
  study::write_analysis(study::analyze_study(study::analysis_input(d, y, response, missing), pool),
                        study::report_heading(d), dir.string());
}

study::StudyDesign paper_l8() {
  return study::load_design(REPOSE_SOURCE_DIR "/designs/pa3200_l8.toml");
}

std::vector<std::vector<double>> table8() {
  return study::read_responses_csv(REPOSE_SOURCE_DIR "/designs/pa3200_table8.csv", 8);
}

TEST(Analysis, PapersTable8GivesTheCorrectRangesAndAnova) {
  const study::StudyDesign d = paper_l8();
  const study::Analysis a = analyze(d, table8(), "aor_deg");
  const study::ColumnRange& A = a.ranges[0];
  const study::ColumnRange& B = a.ranges[1];
  const std::vector<double> kA = {33.085, 32.695, 32.290, 34.905};
  for (std::size_t i = 0; i < 4; ++i) EXPECT_NEAR(A.k[i], kA[i], 5e-5);
  EXPECT_NEAR(A.R, 2.615, 5e-5);
  EXPECT_NEAR(B.k[0], 33.045, 5e-5);
  EXPECT_NEAR(B.k[1], 33.4425, 5e-5);
  EXPECT_NEAR(B.R, 0.3975, 5e-5);
  EXPECT_EQ(a.rank, (std::vector<std::string>{"A", "B"}));
  EXPECT_EQ(A.optimal_level, 2u);  // 60-80 um: the smallest AOR
  const study::AnovaTable& t = a.unpooled;
  EXPECT_NEAR(t.factors[0].ss, 7.9914, 5e-5);
  EXPECT_NEAR(t.factors[1].ss, 0.3160, 5e-5);
  EXPECT_NEAR(t.empty_error.ss, 1.5723, 5e-5);
  EXPECT_EQ(t.empty_error.df, 3);
  EXPECT_EQ(t.pure_error.df, 0);
  EXPECT_NEAR(t.total.ss, 9.8798, 5e-5);
  EXPECT_NEAR(*t.factors[0].f, 5.08, 5e-3);
  EXPECT_NEAR(*t.factors[0].p, 0.107, 5e-4);
  EXPECT_NEAR(*t.factors[1].f, 0.60, 5e-3);
  // Against the correct F(3, 3), not the paper's F(3, 4): not significant at alpha = 0.10.
  EXPECT_NEAR((*t.factors[0].critical)[2], 5.391, 5e-4);
  EXPECT_LT(*t.factors[0].f, (*t.factors[0].critical)[2]);
  EXPECT_TRUE(d.full_factorial);
  // B pooled into the error (4 df): F_A = 5.64, p = 0.064.
  const study::Analysis pooled = analyze(d, table8(), "aor_deg", {{"B"}, false});
  ASSERT_TRUE(pooled.pooled);
  EXPECT_EQ(pooled.pooled->error.df, 4);
  EXPECT_NEAR(*pooled.pooled->factors[0].f, 5.64, 5e-3);
  EXPECT_NEAR(*pooled.pooled->factors[0].p, 0.064, 5e-4);
  // The rule F < 1 pools B as well.
  const study::Analysis rule = analyze(d, table8(), "aor_deg", {{}, true});
  ASSERT_TRUE(rule.pooled);
  EXPECT_EQ(rule.pooled->pooled, (std::vector<std::string>{"B"}));
}

TEST(Analysis, ReportSaysWhatTheNumbersSay) {
  const study::StudyDesign d = paper_l8();
  const fs::path dir = fs::temp_directory_path() / "repose_analysis_report";
  fs::remove_all(dir);
  report(d, table8(), "aor_deg", {{"B"}, false}, {}, dir);
  std::ifstream in(dir / "report.md");
  const std::string report((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(report.find("not at alpha = 0.1 (F_0.10(3, 3) = 5.391)"), std::string::npos) << report;
  EXPECT_NE(report.find("error (pooled: B), p = 0.064"), std::string::npos) << report;
  EXPECT_NE(report.find("hold their interactions"), std::string::npos);
  EXPECT_NE(report.find("| k_4 | 34.9050 |"), std::string::npos);
  for (const char* f : {"range.csv", "anova.csv", "main_effects.svg"})
    EXPECT_TRUE(fs::exists(dir / f));
  // Sentences that read right whatever the factors are called (issue 26), the plain share next
  // to the pure contribution, and no replicate error of 0 df (issue 22, 4b).
  EXPECT_NE(report.find("Factors by their range R = max k - min k, largest first: A (R = 2.6150), "
                        "B (R = 0.3975)."),
            std::string::npos)
      << report;
  EXPECT_NE(report.find("Empty columns: 3 (R = "), std::string::npos);
  EXPECT_EQ(report.find("error (replicates)"), std::string::npos) << report;
  // Unpooled, B's mean square (0.3160) is below the error's (0.5241): its pure contribution
  // (0.3160 - 0.5241) / 9.8798 < 0 reads "below the noise"; its share is 0.3160 / 9.8798.
  EXPECT_NE(report.find("| B | 0.3160 | 1 | 0.3160 | 0.60 | 0.494 | 34.116 | 10.128 | 5.538 | "
                        "2.024 | 3.2 % | below the noise |"),
            std::string::npos)
      << report;
  EXPECT_NE(report.find("share = SS / SS_T; contribution = (SS - df MS_e) / SS_T"),
            std::string::npos);
  std::ifstream csv(dir / "anova.csv");
  const std::string anova((std::istreambuf_iterator<char>(csv)), std::istreambuf_iterator<char>());
  EXPECT_EQ(anova.find("error (replicates)"), std::string::npos) << anova;
  EXPECT_NE(anova.find(",contribution_percent,share_percent,table\n"), std::string::npos);
}

// The y values of the tick labels of main_effects.svg (font-size 11, right-aligned).
std::vector<double> tick_values(const std::string& svg) {
  std::vector<double> ticks;
  const std::string mark = "font-size='11' text-anchor='end'>";
  for (std::size_t at = svg.find(mark); at != std::string::npos; at = svg.find(mark, at + 1))
    ticks.push_back(std::stod(svg.substr(at + mark.size())));
  return ticks;
}

TEST(Analysis, MainEffectsPlotHasRoundTicks) {
  const study::StudyDesign d = paper_l8();
  const fs::path dir = fs::temp_directory_path() / "repose_analysis_ticks";
  fs::remove_all(dir);
  report(d, table8(), "aor_deg", {}, {}, dir);
  std::ifstream in(dir / "main_effects.svg");
  const std::string svg((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::vector<double> ticks = tick_values(svg);
  // Two panels with the same axis: the k span 32.29 .. 34.905 padded by 10 % is 32.03 .. 35.17;
  // a fifth of it, 0.63, rounds up to a step of 1 (of 1, 2 or 5 x 10^k): ticks 32 .. 36.
  ASSERT_EQ(ticks.size(), 10u) << svg;
  for (std::size_t i = 0; i < 5; ++i) {
    EXPECT_DOUBLE_EQ(ticks[i], 32.0 + static_cast<double>(i));
    EXPECT_DOUBLE_EQ(ticks[i + 5], ticks[i]);
  }
  EXPECT_NE(svg.find(">36</text>"), std::string::npos);
}

// Taguchi's intervals at the optimum, by hand (Ross, "Taguchi Techniques for Quality
// Engineering", 2nd ed.): n_eff = N / (1 + sum df of the factors used), CI_1 = sqrt(F_alpha(1,
// f_e) V_e / n_eff), CI_2 = sqrt(F_alpha(1, f_e) V_e (1 / n_eff + 1 / r)). F(1, f_e) = t^2 with
// t from a table (two-sided, Student): t_0.05(4) = 2.131847 (alpha = 0.10), t_0.025(3) =
// 3.182446 (alpha = 0.05).
TEST(Analysis, ConfidenceAndPredictionIntervalsAtTheOptimum) {
  const study::StudyDesign d = paper_l8();
  // B pooled: V_e = (1.5723375 + 0.3160125) / 4 on 4 df; A (p = 0.064) significant at 0.10.
  study::PoolRequest pool{{"B"}, false, 0.10, 3};
  const study::Analysis a = analyze(d, table8(), "aor_deg", pool);
  ASSERT_TRUE(a.optimum);
  EXPECT_EQ(a.significant, (std::vector<std::string>{"A"}));
  const double v_e = (1.5723375 + 0.3160125) / 4, f = 2.131847 * 2.131847;
  EXPECT_NEAR(a.optimum->value, 32.290, 1e-9);  // T_bar + (k_A3 - T_bar)
  EXPECT_DOUBLE_EQ(a.optimum->effective_n, 2);  // 8 / (1 + 3)
  EXPECT_NEAR(a.optimum->mean_half_width, std::sqrt(f * v_e / 2), 1e-6);
  EXPECT_NEAR(a.optimum->confirmation_half_width, std::sqrt(f * v_e * (1.0 / 2 + 1.0 / 3)), 1e-6);
  EXPECT_EQ(a.optimum->confirmation_runs, 3u);

  // Unpooled at alpha = 0.05 against F(3, 3): no factor is significant, so the prediction is the
  // grand mean (n_eff = N); the all-factor prediction is kept apart, k_A3 + k_B1 - T_bar on
  // n_eff = 8 / (1 + 3 + 1).
  const study::Analysis u = analyze(d, table8(), "aor_deg");
  ASSERT_TRUE(u.optimum && u.optimum_all_factors);
  EXPECT_TRUE(u.significant.empty());
  const double grand = (33.085 + 32.695 + 32.290 + 34.905) / 4, v_u = 1.5723375 / 3;
  const double f3 = 3.182446 * 3.182446;
  EXPECT_NEAR(u.optimum->value, grand, 1e-9);
  EXPECT_DOUBLE_EQ(u.optimum->effective_n, 8);
  EXPECT_NEAR(u.optimum->mean_half_width, std::sqrt(f3 * v_u / 8), 1e-6);
  EXPECT_NEAR(u.optimum->confirmation_half_width, std::sqrt(f3 * v_u * (1.0 / 8 + 1)), 1e-6);
  EXPECT_NEAR(u.optimum_all_factors->value, 32.290 + 33.045 - grand, 1e-9);
  EXPECT_DOUBLE_EQ(u.optimum_all_factors->effective_n, 1.6);
  EXPECT_NEAR(u.optimum_all_factors->confirmation_half_width, std::sqrt(f3 * v_u * (1 / 1.6 + 1)),
              1e-6);

  // The report names both intervals and keeps the all-factor prediction apart.
  const fs::path dir = fs::temp_directory_path() / "repose_analysis_intervals";
  fs::remove_all(dir);
  report(d, table8(), "aor_deg", pool, {}, dir);
  std::ifstream in(dir / "report.md");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("Significant at alpha = 0.1 (against error (pooled: B)): A."),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("- CI_1, the 90 % confidence interval of the mean aor_deg at these levels: "
                      "32.290 +- "),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("- CI_2, the 90 % prediction interval of the mean of 3 confirmation runs"),
            std::string::npos)
      << text;
  report(d, table8(), "aor_deg", {}, {}, dir);
  std::ifstream in2(dir / "report.md");
  const std::string text2((std::istreambuf_iterator<char>(in2)), std::istreambuf_iterator<char>());
  EXPECT_NE(text2.find("No factor is significant at alpha = 0.05"), std::string::npos) << text2;
  EXPECT_NE(text2.find("For comparison only, the prediction from every tested factor's best "
                       "level, significant or not (A = 60-80, B = "),
            std::string::npos)
      << text2;
  EXPECT_THROW(analyze(d, table8(), "aor_deg", {{}, false, 0.10, 0}), study::ConfigError);
  EXPECT_THROW(analyze(d, table8(), "aor_deg", {{}, false, 1.5, 1}), study::ConfigError);
}

TEST(Analysis, NoErrorDegreesOfFreedomIsExplainedNotPrinted) {
  // Three two-level factors fill L4(2^3): without replicates the error has no degrees of freedom.
  const fs::path dir = fs::temp_directory_path() / "repose_analysis_nodf";
  fs::create_directories(dir);
  fs::copy_file(REPOSE_SOURCE_DIR "/designs/pa3200_base.toml", dir / "base.toml",
                fs::copy_options::overwrite_existing);
  std::string text = "[study]\nname = \"full\"\nbase = \"base.toml\"\narray = \"L4(2^3)\"\n";
  for (const char* n : {"A", "B", "C"}) {
    text += std::string("[[factor]]\nname = \"") + n +
            "\"\nlevels = [ { label = \"1\", set = { \"material.friction\" = 0.3 } }, "
            "{ label = \"2\", set = { \"material.friction\" = 0.4 } } ]\n";
  }
  std::ofstream(dir / "full.toml") << text;
  const study::StudyDesign d = study::load_design((dir / "full.toml").string());
  const study::Analysis a = analyze(d, {{1.0}, {2.0}, {4.0}, {3.5}}, "y");
  EXPECT_FALSE(a.unpooled.factors[0].f.has_value());
  EXPECT_NE(a.unpooled.error_note.find("no degrees of freedom"), std::string::npos);
  EXPECT_NE(a.unpooled.error_note.find("replicates"), std::string::npos);
  EXPECT_FALSE(a.optimum.has_value());
}

// Sums of squares by least squares: SS of a factor = RSS without it - RSS with all factors.
// With `interaction_01`, also the dummy products of factors 0 and 1 (their interaction).
double rss(const study::StudyDesign& d, const std::vector<std::vector<double>>& y,
           const std::vector<std::size_t>& factors, bool interaction_01 = false) {
  std::vector<double> obs;
  std::vector<std::size_t> run_of;
  for (std::size_t r = 0; r < y.size(); ++r) {
    for (double v : y[r]) {
      obs.push_back(v);
      run_of.push_back(r);
    }
  }
  std::size_t p = 1;
  for (std::size_t f : factors) p += d.factors[f].levels.size() - 1;
  if (interaction_01) p += (d.factors[0].levels.size() - 1) * (d.factors[1].levels.size() - 1);
  Eigen::MatrixXd X =
      Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(obs.size()), static_cast<Eigen::Index>(p));
  Eigen::VectorXd Y(static_cast<Eigen::Index>(obs.size()));
  for (std::size_t i = 0; i < obs.size(); ++i) {
    const auto row = static_cast<Eigen::Index>(i);
    Y(row) = obs[i];
    X(row, 0) = 1;
    Eigen::Index col = 1;
    for (std::size_t f : factors) {
      const int level = d.array.rows[run_of[i]][d.factors[f].column];
      for (int l = 2; l <= static_cast<int>(d.factors[f].levels.size()); ++l, ++col) {
        X(row, col) = level == l ? 1.0 : 0.0;  // dummy coding, level 1 as reference
      }
    }
    if (interaction_01) {
      const int l0 = d.array.rows[run_of[i]][d.factors[0].column];
      const int l1 = d.array.rows[run_of[i]][d.factors[1].column];
      for (int a = 2; a <= static_cast<int>(d.factors[0].levels.size()); ++a) {
        for (int b = 2; b <= static_cast<int>(d.factors[1].levels.size()); ++b, ++col)
          X(row, col) = l0 == a && l1 == b ? 1.0 : 0.0;
      }
    }
  }
  const Eigen::VectorXd beta = X.colPivHouseholderQr().solve(Y);
  return (Y - X * beta).squaredNorm();
}

study::StudyDesign design_on(const std::string& array, std::size_t factors,
                             std::size_t replicates) {
  const fs::path dir = fs::temp_directory_path() / "repose_analysis_glm";
  fs::create_directories(dir);
  fs::copy_file(REPOSE_SOURCE_DIR "/designs/pa3200_base.toml", dir / "base.toml",
                fs::copy_options::overwrite_existing);
  const study::OrthogonalArray a = study::catalogue_array(array);
  std::string text = "[study]\nname = \"glm\"\nbase = \"base.toml\"\narray = \"" + array +
                     "\"\nreplicates = " + std::to_string(replicates) + "\n";
  for (std::size_t f = 0; f < factors; ++f) {
    text += "[[factor]]\nname = \"F" + std::to_string(f) + "\"\ncolumn = " + std::to_string(f + 1) +
            "\nlevels = [";
    for (int l = 1; l <= a.levels[f]; ++l) {
      text += std::string(l > 1 ? ", " : "") + "{ label = \"" + std::to_string(l) +
              "\", set = { \"material.friction\" = " + std::to_string(0.1 * l) + " } }";
    }
    text += "]\n";
  }
  const std::string name =
      "glm_" + std::to_string(a.runs()) + "_" + std::to_string(factors) + ".toml";
  std::ofstream(dir / name) << text;
  return study::load_design((dir / name).string());
}

TEST(Analysis, SumsOfSquaresAgreeWithLeastSquaresOnRandomData) {
  std::mt19937_64 rng(99);
  std::normal_distribution<double> noise(30.0, 2.0);
  const std::vector<std::tuple<std::string, std::size_t, std::size_t>> cases = {
      {"L8(4^1 2^4)", 3, 3}, {"L9(3^4)", 3, 1}, {"L16(4^5)", 3, 2}, {"L18(2^1 3^7)", 5, 1}};
  for (const auto& [array, factors, replicates] : cases) {
    const study::StudyDesign d = design_on(array, factors, replicates);
    std::vector<std::vector<double>> y(d.array.runs());
    for (auto& run : y) {
      for (std::size_t q = 0; q < replicates; ++q) run.push_back(noise(rng));
    }
    const study::Analysis a = analyze(d, y, "y");
    std::vector<std::size_t> all(factors);
    std::iota(all.begin(), all.end(), 0);
    const double full = rss(d, y, all);
    // L18 with factors on columns 1 and 2: their interaction (2 df, orthogonal to every column)
    // has its own row; by least squares it is the fit gained by adding F0 x F1 to the main
    // effects.
    double interaction_ss = 0, interaction_df = 0;
    for (const study::AnovaRow& row : a.unpooled.interactions) {
      interaction_ss += row.ss;
      interaction_df += row.df;
    }
    if (array == "L18(2^1 3^7)") {
      ASSERT_EQ(a.unpooled.interactions.size(), 1u);
      EXPECT_EQ(a.unpooled.interactions[0].source, "F0 x F1");
      EXPECT_EQ(a.unpooled.interactions[0].df, 2);
      const double with_interaction = rss(d, y, all, true);
      EXPECT_NEAR(interaction_ss, full - with_interaction, 1e-9 * full);
    } else {
      EXPECT_TRUE(a.unpooled.interactions.empty()) << array;
    }
    EXPECT_NEAR(a.unpooled.error.ss + interaction_ss, full, 1e-9 * full) << array;
    for (std::size_t f = 0; f < factors; ++f) {
      std::vector<std::size_t> without;
      for (std::size_t g : all) {
        if (g != f) without.push_back(g);
      }
      const double ss = rss(d, y, without) - full;
      EXPECT_NEAR(a.unpooled.factors[f].ss, ss, 1e-9 * a.unpooled.total.ss)
          << array << " factor " << f;
    }
    double total = 0, mean = 0, n = 0;
    for (const auto& run : y) {
      for (double v : run) {
        mean += v;
        ++n;
      }
    }
    mean /= n;
    for (const auto& run : y) {
      for (double v : run) total += (v - mean) * (v - mean);
    }
    EXPECT_NEAR(a.unpooled.total.ss, total, 1e-9 * total) << array;
    EXPECT_EQ(
        a.unpooled.error.df +
            [&] {
              double df = interaction_df;
              for (const auto& row : a.unpooled.factors) df += row.df;
              return df;
            }(),
        n - 1)
        << array;
  }
}

// L18 with factors on columns 1 and 2: their interaction's 2 df are named, not called empty
// columns (issue 26).
TEST(Analysis, L18NamesTheInteractionOfColumnsOneAndTwo) {
  // Four factors (54 combinations in 18 runs; three would be a full factorial, 2 x 3 x 3).
  const study::StudyDesign d = design_on("L18(2^1 3^7)", 4, 1);
  std::vector<std::vector<double>> y;
  for (std::size_t r = 0; r < d.array.runs(); ++r) {
    const int a = d.array.rows[r][0], b = d.array.rows[r][1];
    y.push_back({30 + 0.1 * static_cast<double>(r % 5) + (a == 2 && b == 3 ? 2.0 : 0.0)});
  }
  const fs::path dir = fs::temp_directory_path() / "repose_analysis_l18";
  fs::remove_all(dir);
  report(d, y, "y", {}, {}, dir);
  std::ifstream in(dir / "report.md");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("The interaction F0 x F1 of columns 1 and 2 is orthogonal to every column of "
                      "the array, so its 2 df are its own row, not error."),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("| F0 x F1 | "), std::string::npos) << text;
  const study::Analysis a = analyze(d, y, "y");
  ASSERT_EQ(a.unpooled.interactions.size(), 1u);
  // Empty columns 5 .. 8 hold 8 df; the hidden 2 df are the interaction's, not error.
  EXPECT_EQ(a.unpooled.empty_error.df, 8);
  // A factor alone on column 1: no interaction row, column 2 is empty.
  const study::StudyDesign other = design_on("L18(2^1 3^7)", 1, 1);
  EXPECT_TRUE(analyze(other, y, "y").unpooled.interactions.empty());
}

TEST(FDistribution, CriticalValuesMatchTablesAndLargeDegreesOfFreedom) {
  EXPECT_NEAR(study::f_critical(0.05, 3, 3), 9.277, 5e-4);
  EXPECT_NEAR(study::f_critical(0.05, 1, 3), 10.128, 5e-4);
  EXPECT_NEAR(study::f_critical(0.10, 3, 4), 4.191, 5e-4);
  EXPECT_NEAR(study::f_critical(0.25, 1, 6), 1.621, 5e-4);
  // df2 -> infinity: df1 F tends to chi-square(df1): chi2_0.95(1) = 3.841459, chi2_0.99(10)
  // = 23.209251.
  EXPECT_NEAR(study::f_critical(0.05, 1, 1e6), 3.841459, 1e-4);
  EXPECT_NEAR(study::f_critical(0.01, 10, 1e6), 2.3209251, 1e-4);
  EXPECT_NEAR(study::t_critical_two_sided(0.05, 1e6), 1.959964, 1e-5);
  // Every (df1, df2) on a grid from 1 to 1e6: the value inverts the upper tail.
  for (double df1 : {1.0, 2.0, 3.0, 7.0, 30.0, 1e3, 1e6}) {
    for (double df2 : {1.0, 2.0, 3.0, 7.0, 30.0, 1e3, 1e6}) {
      for (double alpha : study::kAlphas) {
        const double f = study::f_critical(alpha, df1, df2);
        ASSERT_TRUE(std::isfinite(f) && f > 0) << df1 << " " << df2 << " " << alpha;
        EXPECT_NEAR(study::f_upper_tail(f, df1, df2), alpha, 1e-9) << df1 << " " << df2;
      }
    }
  }
}

TEST(Analysis, SignalToNoiseRatios) {
  EXPECT_NEAR(study::signal_to_noise(study::Objective::smaller, {30, 40}),
              -10 * std::log10((900.0 + 1600.0) / 2), 1e-12);
  EXPECT_NEAR(study::signal_to_noise(study::Objective::larger, {30, 40}),
              -10 * std::log10((1 / 900.0 + 1 / 1600.0) / 2), 1e-12);
  EXPECT_NEAR(study::signal_to_noise(study::Objective::nominal, {30, 40}),
              10 * std::log10(35.0 * 35.0 / 50.0), 1e-12);
}

// The paper's L8 with two replicates: A (4 levels) and B (2) are a full factorial, so the
// empty columns carry A x B (3 df); it is tested against the pure error (8 df) as its own row,
// by hand here from the cell means: SS_AB = r sum (ybar_cell - ybar_A - ybar_B + ybar)^2.
TEST(Analysis, FullFactorialWithReplicatesTestsTheInteractionAgainstThePureError) {
  const study::StudyDesign d = paper_l8();
  std::vector<std::vector<double>> y(8);
  const double jitter[8][2] = {{0.2, -0.1}, {-0.3, 0.1}, {0.1, 0.2},  {-0.2, 0.3},
                               {0.0, -0.2}, {0.3, -0.1}, {-0.1, 0.1}, {0.2, -0.3}};
  for (std::size_t r = 0; r < 8; ++r) {
    const int a = d.array.rows[r][d.factors[0].column], b = d.array.rows[r][d.factors[1].column];
    const double cell = 30 + 0.5 * a + (b == 2 ? 0.4 : 0) + (a == 4 && b == 2 ? 3.0 : 0);
    for (double j : jitter[r]) y[r].push_back(cell + j);
  }
  const study::Analysis an = analyze(d, y, "y");
  const study::AnovaTable& t = an.unpooled;
  ASSERT_EQ(t.interactions.size(), 1u);
  const study::AnovaRow& ab = t.interactions[0];
  EXPECT_EQ(ab.source, "A x B");
  EXPECT_EQ(ab.df, 3);
  double mean = 0, ya[5] = {0, 0, 0, 0, 0}, yb[3] = {0, 0, 0}, pure = 0;
  for (std::size_t r = 0; r < 8; ++r) {
    const double m = (y[r][0] + y[r][1]) / 2;
    mean += m / 8;
    ya[d.array.rows[r][0]] += m / 2;
    yb[d.array.rows[r][1]] += m / 4;
    pure += (y[r][0] - m) * (y[r][0] - m) + (y[r][1] - m) * (y[r][1] - m);
  }
  double ss_ab = 0;
  for (std::size_t r = 0; r < 8; ++r) {
    const double m = (y[r][0] + y[r][1]) / 2;
    const double e = m - ya[d.array.rows[r][0]] - yb[d.array.rows[r][1]] + mean;
    ss_ab += 2 * e * e;
  }
  EXPECT_NEAR(ab.ss, ss_ab, 1e-9);
  EXPECT_EQ(t.empty_error.df, 0);
  EXPECT_EQ(t.error.source, "error (replicates)");
  EXPECT_EQ(t.error.df, 8);
  EXPECT_NEAR(t.error.ss, pure, 1e-9);
  ASSERT_TRUE(ab.f);
  EXPECT_NEAR(*ab.f, (ss_ab / 3) / (pure / 8), 1e-9);
  EXPECT_GT(*ab.f, 7.591);  // F_0.01(3, 8) from a table: the interaction is significant
  EXPECT_NEAR(*t.factors[0].f, (t.factors[0].ss / 3) / (pure / 8), 1e-9);
  // Pooled only when asked: then the error has 8 + 3 df and no interaction row.
  const study::Analysis pooled = analyze(d, y, "y", {{"A x B"}, false});
  ASSERT_TRUE(pooled.pooled);
  EXPECT_TRUE(pooled.pooled->interactions.empty());
  EXPECT_EQ(pooled.pooled->error.df, 11);
  EXPECT_NEAR(pooled.pooled->error.ss, pure + ss_ab, 1e-9);
  // The rule F < 1 leaves a significant interaction alone.
  EXPECT_FALSE(analyze(d, y, "y", {{}, true}).pooled.has_value() &&
               analyze(d, y, "y", {{}, true}).pooled->interactions.empty());
  EXPECT_THROW(analyze(d, y, "y", {{"A x C"}, false}), study::ConfigError);
  // The report has the row, says where it comes from and warns the additive prediction.
  const fs::path dir = fs::temp_directory_path() / "repose_analysis_interaction";
  fs::remove_all(dir);
  report(d, y, "y", {}, {}, dir);
  std::ifstream in(dir / "report.md");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("| A x B | "), std::string::npos) << text;
  EXPECT_NE(text.find("- A x B: F = "), std::string::npos) << text;
  EXPECT_NE(text.find("is their interaction: the row A x B, tested against the pure error"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("The interaction A x B is significant"), std::string::npos) << text;
  const std::string anova = text.substr(0, text.find("## Signal-to-noise"));
  EXPECT_EQ(anova.find("| error (empty columns) |"), std::string::npos) << anova;
}

// repose analyze refuses a results directory made by another design, naming what differs
// (issue 26: a changed factor was analysed over the old data).
TEST(Analysis, ResultsOfAnotherDesignAreRefusedNamingWhatDiffers) {
  const fs::path dir = fs::temp_directory_path() / "repose_analysis_fingerprint";
  fs::remove_all(dir);
  fs::create_directories(dir);
  for (const char* f : {"tiny_study.toml", "tiny_base.toml"})
    fs::copy_file(fs::path(REPOSE_SOURCE_DIR "/tests/data") / f, dir / f);
  const study::StudyDesign d = study::load_design((dir / "tiny_study.toml").string());
  const fs::path results = dir / "results";
  study::prepare_study_directory(d, results.string(), 0, 0);
  EXPECT_NO_THROW(study::check_results_belong_to(d, results.string()));
  auto refusal = [&](const std::string& from, const std::string& to) -> std::string {
    std::ifstream in(dir / "tiny_study.toml");
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    text.replace(text.find(from), from.size(), to);
    std::ofstream(dir / "changed.toml") << text;
    const study::StudyDesign changed = study::load_design((dir / "changed.toml").string());
    try {
      study::responses_from_runs_csv(changed, (results / "runs.csv").string());
    } catch (const study::ConfigError& e) {
      return e.what();
    }
    return "";
  };
  std::ofstream(results / "runs.csv") << study::runs_csv_header(d) << "\n";
  // Another level value under the same label, another key, another replicate count.
  const std::string value =
      refusal("\"material.rolling_resistance\" = 0.5", "\"material.rolling_resistance\" = 0.7");
  EXPECT_NE(value.find("(fingerprint.txt differs): the plan differs: "), std::string::npos)
      << value;
  EXPECT_NE(value.find("material.rolling_resistance = 0.5"), std::string::npos) << value;
  EXPECT_NE(value.find("material.rolling_resistance = 0.7"), std::string::npos) << value;
  const std::string key = refusal("\"material.rolling_resistance\" = 0.2",
                                  "\"material.wall_rolling_resistance\" = 0.2");
  EXPECT_NE(key.find("material.wall_rolling_resistance"), std::string::npos) << key;
  const std::string size = refusal("replicates = 2", "replicates = 3");
  EXPECT_NE(size.find("a differently sized design: the results have 8 jobs (study tiny), the "
                      "design 4 runs x 3 replicate(s) = 12"),
            std::string::npos)
      << size;
  EXPECT_EQ(size.find("missing or failed"), std::string::npos) << size;
}

TEST(Analysis, MalformedResponseFilesAreRefused) {
  const fs::path dir = fs::temp_directory_path() / "repose_responses";
  fs::create_directories(dir);
  auto error_of = [&dir](const std::string& name, const std::string& text) -> std::string {
    std::ofstream(dir / name) << text;
    try {
      study::read_responses_csv((dir / name).string(), 4);
    } catch (const study::ConfigError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_EQ(error_of("ok.csv", "run,y1,y2\n1,3,4\n2,3,4\n3,3,4\n4,3,4\n"), "");
  EXPECT_NE(error_of("missing.csv", "run,y\n1,3\n2,3\n4,3\n").find("runs 3 are missing"),
            std::string::npos);
  EXPECT_NE(error_of("text.csv", "run,y\n1,3\n2,abc\n3,3\n4,3\n")
                .find("text.csv:3: column y: \"abc\" is not a number"),
            std::string::npos);
  EXPECT_NE(error_of("count.csv", "run,y\n1,3\n2,3\n3,3\n4,3\n5,3\n")
                .find("not a run number from 1 to 4"),
            std::string::npos);
  EXPECT_NE(error_of("twice.csv", "run,y\n1,3\n1,3\n3,3\n4,3\n").find("run 1 appears twice"),
            std::string::npos);
  EXPECT_NE(error_of("header.csv", "trial,y\n1,3\n").find("needs a 'run' column"),
            std::string::npos);
  EXPECT_NE(error_of("cells.csv", "run,y\n1,3,4\n").find("3 cells, the header has 2"),
            std::string::npos);
}

}  // namespace
}  // namespace repose::test

namespace repose::test {
namespace {

// A runs.csv row of job (run, replicate) of d, ok, its response `value` (text as written).
study::RunsRow job_row(const study::StudyDesign& d, std::size_t run, std::size_t replicate,
                       const std::string& value) {
  study::RunsRow row;
  row.run = run;
  row.replicate = replicate;
  row.seed = 7;
  for (std::size_t f = 0; f < d.factors.size(); ++f)
    row.levels.push_back(d.factors[f].levels[d.run_levels(run)[f]].label);
  const std::vector<std::string> columns = study::recorded_result_columns();
  for (const std::string& c : columns) row.results.push_back(c == d.response ? value : "");
  return row;
}

TEST(Analysis, AMissingJobIsRefusedOrEstimatedByItsRunMeanWithOneDegreeOfFreedomLess) {
  // The tiny study: L4, mu in column 1, mu_r in column 2, column 3 empty; 2 replicates.
  const study::StudyDesign d = study::load_design(REPOSE_SOURCE_DIR "/tests/data/tiny_study.toml");
  ASSERT_EQ(d.array.runs(), 4u);
  ASSERT_EQ(d.replicates, 2u);
  const double y[4][2] = {{30.1, 31.3}, {33.0, 32.2}, {28.4, 0}, {35.5, 34.1}};
  const fs::path dir = fs::temp_directory_path() / "repose_missing_test";
  fs::create_directories(dir);
  const std::string path = (dir / "runs.csv").string();
  study::RunsTable runs;
  runs.factors = study::factor_names(d);
  runs.result_columns = study::recorded_result_columns();
  for (std::size_t r = 0; r < 4; ++r) {
    for (std::size_t q = 0; q < 2; ++q) {
      const bool failed = r == 2 && q == 1;
      runs.rows.push_back(job_row(d, r, q, failed ? std::string() : std::to_string(y[r][q])));
      if (failed) {
        runs.rows.back().status = study::RunStatus::failed;
        runs.rows.back().failure = "numerical blow-up";
      }
    }
  }
  std::ofstream(path) << study::runs_csv_text(runs);
  try {
    study::responses_from_runs_csv(d, path);
    FAIL() << "a missing job was accepted";
  } catch (const study::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("run/replicate 3/2"), std::string::npos) << e.what();
  }
  std::vector<study::MissingValue> missing;
  const std::vector<std::vector<double>> filled =
      study::responses_from_runs_csv(d, path, study::MissingPolicy::run_mean, &missing);
  ASSERT_EQ(missing.size(), 1u);
  EXPECT_EQ(missing[0].run, 2u);
  EXPECT_EQ(missing[0].replicate, 1u);
  EXPECT_DOUBLE_EQ(filled[2][1], 28.4);  // the mean of the one other replicate
  const study::Analysis a = analyze(d, filled, d.response, {}, missing);

  // Independently: sums of squares of the filled table; degrees of freedom less one each for the
  // replicate error and the total.
  double total = 0, squares = 0;
  for (const auto& run : filled)
    for (double v : run) total += v, squares += v * v;
  const double cf = total * total / 8;
  auto factor_ss = [&](std::size_t column) {
    double k[2] = {0, 0};
    for (std::size_t r = 0; r < 4; ++r)
      k[d.array.rows[r][column] - 1] += filled[r][0] + filled[r][1];
    return k[0] * k[0] / 4 + k[1] * k[1] / 4 - cf;
  };
  double pure = 0, between = 0;
  for (const auto& run : filled) {
    const double m = (run[0] + run[1]) / 2;
    pure += (run[0] - m) * (run[0] - m) + (run[1] - m) * (run[1] - m);
    between += 2 * m * m;
  }
  // L4 with two factors is their full factorial: column 3 is the interaction mu x mu_r (1 df),
  // tested like the factors against the pure error (3 df).
  const double interaction = between - cf - factor_ss(0) - factor_ss(1);
  EXPECT_DOUBLE_EQ(a.unpooled.pure_error.df, 3);  // 4 x (2 - 1) - 1
  EXPECT_DOUBLE_EQ(a.unpooled.total.df, 6);       // 8 - 1 - 1
  EXPECT_DOUBLE_EQ(a.unpooled.empty_error.df, 0);
  ASSERT_EQ(a.unpooled.interactions.size(), 1u);
  EXPECT_EQ(a.unpooled.interactions[0].source, "mu x mu_r");
  EXPECT_DOUBLE_EQ(a.unpooled.interactions[0].df, 1);
  EXPECT_NEAR(a.unpooled.interactions[0].ss, interaction, 1e-9);
  EXPECT_NEAR(a.unpooled.pure_error.ss, pure, 1e-9);
  EXPECT_NEAR(a.unpooled.total.ss, squares - cf, 1e-9);
  EXPECT_EQ(a.unpooled.error.source, "error (replicates)");
  const double ms_e = pure / 3;
  ASSERT_TRUE(a.unpooled.factors[0].f.has_value());
  EXPECT_NEAR(*a.unpooled.factors[0].f, factor_ss(0) / ms_e, 1e-9 * factor_ss(0) / ms_e);
  EXPECT_EQ(a.missing.size(), 1u);

  // The report says so.
  report(d, filled, d.response, {}, missing, dir);
  std::ifstream in(dir / "report.md");
  const std::string report((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(report.find("**Missing values.** 1 job(s)"), std::string::npos);
  EXPECT_NE(report.find("3/2 = 28.400"), std::string::npos) << report;
  EXPECT_THROW(study::parse_missing_policy("zero"), study::ConfigError);

  // runs.csv lines that name no valid job are refused with file and line (fuzzing found an
  // unchecked number conversion here).
  const std::string header = study::runs_csv_header(d) + "\n";
  const std::string ok = study::runs_csv_row(job_row(d, 0, 0, "30"));
  const std::string fields = std::to_string(std::count(ok.begin(), ok.end(), ',') + 1);
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"," + ok.substr(2), "runs.csv:2: column 1 (run): run '' is not a whole number"},
      {"5" + ok.substr(1), "runs.csv:2: run 5, replicate 1 is not a job of the design"},
      {"1,x" + ok.substr(3), "runs.csv:2: column 2 (replicate): replicate 'x'"},
      {ok + ok, "runs.csv:3: run 1, replicate 1 is listed twice"},
      {"1,1\n", "runs.csv:2: 2 fields, the header has " + fields},
      {"1,1,\"x\"y" + ok.substr(3), "runs.csv:2:8: text after the closing quote"}};
  for (const auto& [row, message] : bad) {
    std::ofstream(path) << header << row;
    try {
      study::responses_from_runs_csv(d, path);
      FAIL() << "accepted: " << row;
    } catch (const study::ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace repose::test
