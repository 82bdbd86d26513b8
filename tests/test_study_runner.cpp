// The study runner on a tiny study (four runs x two replicates, about a second per job):
// shards merged equal to a local run, refusals of missing, repeated, foreign or unfinished shards;
// results independent of the worker count, resume after a lost job, refusal of a foreign
// directory, a clean interrupt.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "scratch_directory.hpp"
#include "study/analysis/analysis.hpp"
#include "study/runner/study_analysis.hpp"
#include "study/runner/study_runner.hpp"

namespace repose::test {
namespace {

namespace fs = std::filesystem;

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// An empty directory for a test; other checkouts on the machine run these tests too, so each
// process has its own.
fs::path fresh(const std::string& name) {
  const fs::path dir = scratch_directory() / "runner" / name;
  fs::remove_all(dir);
  return dir;
}

// A full-factorial design NAME on the tiny test (tests/data/tiny_base.toml, copied into dir):
// the [study] header, then `rest` (its replicates and factors). Returns the design's path.
std::string tiny_design(const fs::path& dir, const std::string& name, const std::string& rest) {
  fs::create_directories(dir);
  fs::copy_file(REPOSE_SOURCE_DIR "/tests/data/tiny_base.toml", dir / "tiny_base.toml");
  std::ofstream(dir / (name + ".toml"))
      << "[study]\nname = \"" << name
      << "\"\nbase = \"tiny_base.toml\"\narray = \"full_factorial\"\n"
      << rest;
  return (dir / (name + ".toml")).string();
}

study::StudyDesign tiny() {
  return study::load_design(REPOSE_SOURCE_DIR "/tests/data/tiny_study.toml");
}

study::StudyRunSummary run(const study::StudyDesign& d, const fs::path& out, unsigned jobs,
                           const std::atomic<bool>* interrupt = nullptr) {
  study::StudyRunOptions o;
  o.out_dir = out.string();
  o.jobs = jobs;
  o.quiet = true;
  o.interrupt = interrupt;
  return study::run_study(d, o);
}

TEST(StudyRunner, RunsCsvIsTheSameForOneAndTwoWorkers) {
  const study::StudyDesign d = tiny();
  const fs::path one = fresh("jobs1"), two = fresh("jobs2");
  const study::StudyRunSummary a = run(d, one, 1);
  const study::StudyRunSummary b = run(d, two, 2);
  EXPECT_EQ(a.finished, 8u);
  EXPECT_EQ(b.finished, 8u);
  EXPECT_EQ(a.failed, 0u);
  const std::string csv = read(one / "runs.csv");
  EXPECT_EQ(csv, read(two / "runs.csv"));
  // Header plus one row per job, in (run, replicate) order.
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 9);
  EXPECT_EQ(csv.rfind(study::runs_csv_header(d), 0), 0u);
  EXPECT_NE(csv.find("\n4,2,"), std::string::npos);
  for (const char* f : {"design.toml", "base.toml", "plan.txt", "fingerprint.txt", "timing.csv"}) {
    EXPECT_TRUE(fs::exists(one / f)) << f;
  }
  // Each job's final pile, the same picture whichever worker ran it.
  for (const char* job : {"run_0001_rep_01", "run_0004_rep_02"}) {
    const std::string pile = read(one / "runs" / (std::string(job) + ".pile.svg"));
    EXPECT_EQ(pile.rfind("<svg", 0), 0u) << job;
    EXPECT_NE(pile.find("<circle"), std::string::npos) << job;
    EXPECT_EQ(pile, read(two / "runs" / (std::string(job) + ".pile.svg"))) << job;
  }
}

TEST(StudyRunner, ResumesAndRefusesAnotherStudysDirectory) {
  const study::StudyDesign d = tiny();
  const fs::path dir = fresh("resume");
  run(d, dir, 2);
  const std::string complete = read(dir / "runs.csv");
  fs::remove(dir / "runs" / "run_0003_rep_02.csv");
  const study::StudyRunSummary again = run(d, dir, 2);
  EXPECT_EQ(again.ran_now, 1u);
  EXPECT_EQ(read(dir / "runs.csv"), complete);
  study::StudyDesign other = d;
  other.seed = 12;
  EXPECT_THROW(run(other, dir, 2), study::ConfigError);
  study::StudyDesign modified = d;
  study::apply_key(modified.base, "material.density", "1100.0", "test");
  EXPECT_THROW(run(modified, dir, 2), study::ConfigError);
  EXPECT_EQ(read(dir / "runs.csv"), complete) << "a refused run must not touch the results";
}

TEST(StudyRunner, AnInterruptKeepsFinishedJobsAndTheStudyResumes) {
  const study::StudyDesign d = tiny();
  const fs::path reference = fresh("reference"), dir = fresh("interrupted");
  run(d, reference, 2);
  std::atomic<bool> stop{false};
  std::thread trigger([&] {
    while (!fs::exists(dir / "runs" / "run_0001_rep_02.csv")) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    stop = true;
  });
  const study::StudyRunSummary cut = run(d, dir, 1, &stop);
  trigger.join();
  EXPECT_TRUE(cut.interrupted);
  EXPECT_GE(cut.finished, 2u);
  EXPECT_LT(cut.finished, 8u);
  const study::StudyRunSummary rest = run(d, dir, 2);
  EXPECT_FALSE(rest.interrupted);
  EXPECT_EQ(rest.ran_now, 8u - cut.finished);
  EXPECT_EQ(read(dir / "runs.csv"), read(reference / "runs.csv"));
}

// A job stopped by the interrupt is checkpointed (summary.stopped: the time its checkpoint file
// holds), and the next session resumes it from there (summary.resumed) to the same runs.csv.
TEST(StudyRunner, AStoppedJobIsCheckpointedAndTheNextSessionResumesItFromThere) {
  const study::StudyDesign d = tiny();
  const fs::path reference = fresh("reference_checkpointed"), dir = fresh("checkpointed");
  run(d, reference, 1);
  const fs::path checkpoint = dir / "runs" / "run_0001_rep_01.checkpoint";
  std::atomic<bool> stop{false};
  std::thread trigger([&] {
    while (!fs::exists(checkpoint)) std::this_thread::sleep_for(std::chrono::milliseconds(5));
    stop = true;
  });
  study::StudyRunOptions o;
  o.out_dir = dir.string();
  o.jobs = 1;
  o.quiet = true;
  o.interrupt = &stop;
  o.checkpoint_every_s = 0.05;
  const study::StudyRunSummary cut = study::run_study(d, o);
  trigger.join();
  ASSERT_TRUE(cut.interrupted);
  ASSERT_EQ(cut.stopped.size(), 1u);
  EXPECT_TRUE(cut.resumed.empty());
  const study::AorCheckpoint saved = study::parse_checkpoint(read(checkpoint));
  EXPECT_EQ(cut.stopped[0].run, 0u);
  EXPECT_EQ(cut.stopped[0].replicate, 0u);
  EXPECT_EQ(cut.stopped[0].rank, 0);
  EXPECT_EQ(cut.stopped[0].time_s, saved.time_s);
  EXPECT_GT(saved.time_s, 0.0);
  o.interrupt = nullptr;
  const study::StudyRunSummary rest = study::run_study(d, o);
  ASSERT_EQ(rest.resumed.size(), 1u);
  EXPECT_EQ(rest.resumed[0].run, 0u);
  EXPECT_EQ(rest.resumed[0].time_s, saved.time_s);
  EXPECT_TRUE(rest.stopped.empty());
  EXPECT_FALSE(fs::exists(checkpoint));
  EXPECT_EQ(read(dir / "runs.csv"), read(reference / "runs.csv"));
}

TEST(StudyRunner, RanksCsvListsEachRanksResumedAndCheckpointedJobsInJobOrder) {
  study::StudyRunSummary s;
  s.ranks = 3;
  s.busy_s_by_rank = {12.5, 30.25, 0};
  s.jobs_by_rank = {1, 2, 0};
  s.resumed = {{2, 1, 1, 0.5}, {0, 0, 1, 0.125}, {1, 0, 0, 0.25}};
  s.stopped = {{3, 0, 1, 1.0 / 3.0}};
  EXPECT_EQ(study::ranks_csv_text(s),
            "rank,jobs,busy_s,resumed,checkpointed\n"
            "0,1,12.500,run_0002_rep_01@0.250000,\n"
            "1,2,30.250,run_0001_rep_01@0.125000 run_0003_rep_02@0.500000,"
            "run_0004_rep_01@0.333333\n"
            "2,0,0.000,,\n");
}

}  // namespace
}  // namespace repose::test

namespace repose::test {
namespace {

TEST(StudyRunner, AFailedJobIsRecordedWithItsReasonAndTheStudyGoesOn) {
  // Level "coarse" measures with 5 mm columns: two columns on the 14 mm plate, no heap to fit.
  const fs::path dir = fresh("failing");
  const study::StudyDesign d = study::load_design(
      tiny_design(dir, "failing",
                  "[[factor]]\nname = \"columns\"\nlevels = [\n"
                  "  { label = \"auto\", set = { \"measure.column_width\" = 0.0 } },\n"
                  "  { label = \"coarse\", set = { \"measure.column_width\" = 5e-3 } },\n]\n"));
  const study::StudyRunSummary s = run(d, dir / "out", 2);
  EXPECT_EQ(s.finished, 2u);
  EXPECT_EQ(s.failed, 1u);
  EXPECT_FALSE(s.interrupted);
  const std::string csv = read(dir / "out" / "runs.csv");
  EXPECT_NE(csv.find("\n1,1,"), std::string::npos);
  EXPECT_NE(csv.find(",ok,"), std::string::npos);
  EXPECT_NE(csv.find(",failed,"), std::string::npos);
  EXPECT_NE(csv.find("the heap could not be measured: the plate holds only 2 contour columns"),
            std::string::npos)
      << csv;
}

}  // namespace
}  // namespace repose::test

namespace repose::test {
namespace {

TEST(StudyRunner, ShardsMergedEqualTheLocalRun) {
  const study::StudyDesign d = tiny();
  const fs::path local = fresh("shard_local"), merged = fresh("shard_merged");
  run(d, local, 2);
  std::vector<std::string> dirs;
  std::size_t jobs = 0;
  for (std::size_t k = 1; k <= 3; ++k) {
    study::StudyRunOptions o;
    o.out_dir = fresh("shard_" + std::to_string(k)).string();
    o.jobs = 2;
    o.quiet = true;
    o.shard = k;
    o.shards = 3;
    const study::StudyRunSummary s = study::run_study(d, o);
    EXPECT_EQ(s.finished, s.total);
    jobs += s.total;
    dirs.push_back(o.out_dir);
  }
  EXPECT_EQ(jobs, 8u);  // every job in exactly one shard
  // Balanced by estimated cost: every run of the tiny study costs the same, so 3, 3, 2 jobs.
  const std::vector<std::size_t> a = study::shard_assignment(d, 3);
  for (std::size_t k = 0; k < 3; ++k) EXPECT_GE(std::count(a.begin(), a.end(), k), 2) << k;

  // A missing shard, a repeated one and a foreign one are refused before anything is written.
  auto refusal = [&](const std::vector<std::string>& given, const study::StudyDesign& design) {
    try {
      study::merge_shards(design, given, merged.string());
    } catch (const study::ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("(accepted)");
  };
  EXPECT_NE(refusal({dirs[0], dirs[2]}, d).find("shard 2/3 is missing"), std::string::npos);
  EXPECT_NE(refusal({dirs[0], dirs[1], dirs[1]}, d).find("given twice"), std::string::npos);
  study::StudyDesign other = d;
  other.seed = 12;
  EXPECT_NE(refusal(dirs, other).find("different design or configuration"), std::string::npos);
  EXPECT_NE(refusal({dirs[0], dirs[1], local.string()}, d).find("not a shard"), std::string::npos);
  EXPECT_FALSE(fs::exists(merged));

  const study::StudyRunSummary m = study::merge_shards(d, dirs, merged.string());
  EXPECT_EQ(m.finished, 8u);
  EXPECT_EQ(m.ran_now, 0u);
  EXPECT_EQ(read(merged / "runs.csv"), read(local / "runs.csv"));

  // A shard's directory cannot be resumed as a whole study, nor as another shard.
  EXPECT_THROW(run(d, dirs[0], 1), study::ConfigError);
  study::StudyRunOptions o;
  o.out_dir = dirs[0];
  o.quiet = true;
  o.shard = 2;
  o.shards = 3;
  EXPECT_THROW(study::run_study(d, o), study::ConfigError);
}

TEST(StudyRunner, UnfinishedShardIsRefused) {
  const study::StudyDesign d = tiny();
  std::vector<std::string> dirs;
  for (std::size_t k = 1; k <= 2; ++k) {
    study::StudyRunOptions o;
    o.out_dir = fresh("unfinished_" + std::to_string(k)).string();
    o.jobs = 2;
    o.quiet = true;
    o.shard = k;
    o.shards = 2;
    study::run_study(d, o);
    dirs.push_back(o.out_dir);
  }
  // Lose one finished job of shard 2.
  for (const auto& e : fs::directory_iterator(fs::path(dirs[1]) / "runs")) {
    if (e.path().extension() == ".csv") {
      fs::remove(e.path());
      break;
    }
  }
  const fs::path merged = fresh("unfinished_merged");
  try {
    study::merge_shards(d, dirs, merged.string());
    FAIL() << "an unfinished shard must be refused";
  } catch (const study::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("shard 2/2"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("unfinished"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(merged / "runs.csv"));
}

}  // namespace
}  // namespace repose::test

namespace repose::test {
namespace {

TEST(StudyRunner, ABlownUpRunFailsWithItsStepAndTheAnalysisRefusesUnlessTold) {
  // A Hamaker constant of 1e-10 J (physical ones are 1e-21 to 1e-18 J) makes the van der Waals
  // force so steep near contact that the time step, set by the springs, cannot follow it: the
  // integration blows up within the first check interval.
  const fs::path dir = fresh("blowup");
  const study::StudyDesign d = study::load_design(
      tiny_design(dir, "blowup",
                  "replicates = 2\n[[factor]]\nname = \"hamaker\"\nlevels = [\n"
                  "  { label = \"PA3200\", set = { \"material.hamaker\" = 6.5e-20 } },\n"
                  "  { label = \"absurd\", set = { \"material.hamaker\" = 1e-10 } },\n]\n"));
  const study::StudyRunSummary s = run(d, dir / "out", 2);
  EXPECT_EQ(s.finished, 4u);
  EXPECT_EQ(s.failed, 2u);  // both replicates of run 2
  const std::string csv = read(dir / "out" / "runs.csv");
  EXPECT_NE(csv.find("\n1,1,"), std::string::npos);
  EXPECT_NE(csv.find("\n2,2,"), std::string::npos);
  EXPECT_NE(csv.find("numerical blow-up in the settle phase at step "), std::string::npos) << csv;
  EXPECT_NE(csv.find("above solver.blowup_speed"), std::string::npos) << csv;
  // The blown-up job's picture shows the pile as it blew up, marked as failed.
  const std::string pile = read(dir / "out" / "runs" / "run_0002_rep_01.pile.svg");
  EXPECT_NE(pile.find("FAILED run, no result: numerical blow-up"), std::string::npos);
  // The failed rows carry no response value.
  std::istringstream rows(csv);
  std::string line;
  std::getline(rows, line);
  while (std::getline(rows, line)) {
    if (line.rfind("2,", 0) == 0) {
      EXPECT_NE(line.find(",failed,"), std::string::npos) << line;
      EXPECT_EQ(line.find(",ok,"), std::string::npos) << line;
    }
  }
  EXPECT_NE(read(dir / "out" / "summary.md").find("failed: numerical blow-up"), std::string::npos);
  // The analysis refuses, and says how it could go on; run 2 has no replicate left, so even the
  // missing-value estimate is refused.
  const std::string runs = (dir / "out" / "runs.csv").string();
  try {
    study::responses_from_runs_csv(d, runs);
    FAIL() << "an analysis with failed runs was accepted";
  } catch (const study::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("2/1, 2/2"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("--missing run-mean"), std::string::npos) << e.what();
  }
  try {
    study::responses_from_runs_csv(d, runs, study::MissingPolicy::run_mean);
    FAIL() << "a run with no replicate was estimated";
  } catch (const study::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("no missing-value estimate"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace repose::test

namespace repose::test {
namespace {

// Eight short jobs (a 3 mm fill of the tiny test, about 65 disks), for the thread pool under
// ThreadSanitizer as much as for determinism: 1 worker, and 4 workers interrupted after the first
// finished job then resumed on 3, give the same runs.csv byte for byte.
TEST(StudyRunner, ManyShortJobsGiveTheSameRunsCsvWhateverTheWorkersAndInterrupts) {
  const fs::path dir = fresh("short_jobs");
  const study::StudyDesign d = study::load_design(tiny_design(
      dir, "short",
      "replicates = 2\n[[factor]]\nname = \"mu\"\nlevels = [\n"
      "  { label = \"0.2\", set = { \"material.friction\" = 0.2, \"test.fill_height\" = 3e-3, "
      "\"measure.column_width\" = 0.4e-3 } },\n"
      "  { label = \"0.4\", set = { \"material.friction\" = 0.4, \"test.fill_height\" = 3e-3, "
      "\"measure.column_width\" = 0.4e-3 } },\n"
      "  { label = \"0.6\", set = { \"material.friction\" = 0.6, \"test.fill_height\" = 3e-3, "
      "\"measure.column_width\" = 0.4e-3 } },\n"
      "  { label = \"0.8\", set = { \"material.friction\" = 0.8, \"test.fill_height\" = 3e-3, "
      "\"measure.column_width\" = 0.4e-3 } },\n"
      "]\n"));
  const study::StudyRunSummary one = run(d, dir / "one", 1);
  EXPECT_EQ(one.finished, 8u);
  EXPECT_EQ(one.failed, 0u);
  std::atomic<bool> stop{false};
  std::thread trigger([&] {
    while (
        !fs::exists(dir / "four" / "runs") ||
        std::none_of(fs::directory_iterator(dir / "four" / "runs"), fs::directory_iterator(),
                     [](const fs::directory_entry& e) { return e.path().extension() == ".csv"; })) {
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    stop = true;
  });
  const study::StudyRunSummary cut = run(d, dir / "four", 4, &stop);
  trigger.join();
  EXPECT_GE(cut.finished, 1u);
  const study::StudyRunSummary rest = run(d, dir / "four", 3);
  EXPECT_EQ(rest.finished, 8u);
  EXPECT_EQ(cut.finished + rest.ran_now, 8u) << "every job run exactly once";
  EXPECT_EQ(read(dir / "four" / "runs.csv"), read(dir / "one" / "runs.csv"));
}

TEST(StudyRunner, ProgressShowsThePhaseItsTimeLeftAndTheThreads) {
  EXPECT_EQ(study::job_progress({study::AorPhase::lift, 0.1, 100, 1000, 25.4, 2}),
            "lift ~25 s, 2 threads");
  EXPECT_EQ(study::job_progress({study::AorPhase::rest, 0.2, 100, 1000, 7.6, 1}), "rest <8 s");
  EXPECT_EQ(study::job_progress({study::AorPhase::fill, 0, 0, 0, 0, 1}), "fill");
}

}  // namespace
}  // namespace repose::test

namespace repose::test {
namespace {

// Level labels with a comma and quotes, and one labelled "failed", on short jobs
// (tests/data/labels_study.toml): runs.csv quotes them and reads back equal, no job is counted
// failed for its label, and the analysis finds every run.
TEST(StudyRunner, LabelsWithCommasQuotesOrFailedRunAndAnalyseCorrectly) {
  const study::StudyDesign d =
      study::load_design(REPOSE_SOURCE_DIR "/tests/data/labels_study.toml");
  const fs::path dir = fresh("labels");
  const study::StudyRunSummary s = run(d, dir, 2);
  EXPECT_EQ(s.finished, 8u);
  EXPECT_EQ(s.failed, 0u) << "a level labelled failed is not a failed job";
  const std::string csv = read(dir / "runs.csv");
  EXPECT_NE(csv.find(",\"20-40 um, sieved\",failed,ok,"), std::string::npos) << csv;
  EXPECT_NE(csv.find(",\"the \"\"fine\"\" cut\",ok,ok,"), std::string::npos) << csv;

  // Write -> read -> equal, field by field and byte for byte.
  const study::RunsTable table = study::read_runs_csv((dir / "runs.csv").string());
  EXPECT_EQ(study::runs_csv_text(table), csv);
  EXPECT_EQ(table.factors, (std::vector<std::string>{"size", "grade"}));
  EXPECT_EQ(table.result_columns, study::recorded_result_columns());
  ASSERT_EQ(table.rows.size(), 8u);
  for (std::size_t j = 0; j < 8; ++j) {
    const study::RunsRow& row = table.rows[j];
    EXPECT_EQ(row.run, j / 2);
    EXPECT_EQ(row.replicate, j % 2);
    EXPECT_EQ(row.status, study::RunStatus::ok);
    const std::vector<std::size_t> levels = d.run_levels(row.run);
    EXPECT_EQ(row.levels[0], d.factors[0].levels[levels[0]].label);
    EXPECT_EQ(row.levels[1], d.factors[1].levels[levels[1]].label);
    EXPECT_EQ(row.seed, d.run_config(row.run, row.replicate).solver.seed);
  }
  EXPECT_EQ(study::parse_runs_row(study::runs_csv_row(table.rows[5]), "row 6").levels,
            table.rows[5].levels);

  // The analysis has a response for every job, and the report names the levels as labelled.
  const std::vector<std::vector<double>> y =
      study::responses_from_runs_csv(d, (dir / "runs.csv").string());
  ASSERT_EQ(y.size(), 4u);
  for (const auto& run_y : y) EXPECT_EQ(run_y.size(), 2u);
  const study::StudyAnalysis a = study::analyze_study(study::analysis_input(d, y, d.response));
  study::write_analysis(a, study::report_heading(d), dir.string());
  const std::string report = read(dir / "report.md");
  EXPECT_NE(report.find("| 1 | 20-40 um, sieved | failed |"), std::string::npos) << report;
  EXPECT_NE(read(dir / "range.csv").find("1,size,\"20-40 um, sieved\","), std::string::npos)
      << read(dir / "range.csv");
  EXPECT_NE(read(dir / "summary.md").find("| 4 | 2 | the \"fine\" cut | ok |"), std::string::npos)
      << read(dir / "summary.md");
}

}  // namespace
}  // namespace repose::test

namespace repose::test {
namespace {

// The contact law as a factor: one level the paper's linear law, the other Hertz-Mindlin, on the
// same spheres; both run, and each job's configuration carries its law.
TEST(StudyRunner, TheContactLawIsAFactorOfADesign) {
  const fs::path dir = fresh("laws");
  fs::create_directories(dir);
  std::ofstream(dir / "laws_base.toml")
      << "[material]\neffective_modulus = 1.0e5\nmass_model = \"sphere\"\nhamaker = 0.0\n"
         "youngs_modulus = 2.0e5\nrestitution = 0.5\nimpact_speed = 0.5\n"
         "[psd]\nmin = 0.4e-3\nmax = 0.6e-3\n"
         "[test]\ncylinder_diameter = 6.0e-3\ncylinder_height = 8.0e-3\nplate_width = 14.0e-3\n"
         "lift_speed = 0.05\n"
         "[solver]\nrest_speed = 2.0e-3\nsettle_time_limit = 0.05\nrest_time_limit = 0.15\n"
         "check_interval = 2.0e-3\n[measure]\ncolumn_width = 0.6e-3\n";
  std::ofstream(dir / "laws.toml")
      << "[study]\nname = \"laws\"\nbase = \"laws_base.toml\"\narray = \"full_factorial\"\n"
         "[[factor]]\nname = \"law\"\nlevels = [\n"
         "  { label = \"linear\", set = { \"material.contact_law\" = \"linear\" } },\n"
         "  { label = \"Hertz-Mindlin\", set = { \"material.contact_law\" = \"hertz_mindlin\" } "
         "},\n"
         "]\n";
  const study::StudyDesign d = study::load_design((dir / "laws.toml").string());
  const study::StudyRunSummary s = run(d, dir / "out", 2);
  EXPECT_EQ(s.finished, 2u);
  EXPECT_EQ(s.failed, 0u);
  const std::string csv = read(dir / "out" / "runs.csv");
  EXPECT_NE(csv.find(",Hertz-Mindlin,"), std::string::npos) << csv;
  EXPECT_EQ(csv.find(",failed,"), std::string::npos) << csv;
  // Each job ran its own law: Hertz-Mindlin's time step (sized for impacts at 0.5 m/s, from E)
  // is not the linear law's (from E*), so the two rows' time_step_s differ.
  std::istringstream rows(csv);
  std::string header, line;
  std::getline(rows, header);
  std::size_t column = 0;
  {
    std::istringstream h(header);
    std::string name;
    while (std::getline(h, name, ',') && name != "time_step_s") ++column;
  }
  std::vector<std::string> steps;
  while (std::getline(rows, line)) {
    std::istringstream l(line);
    std::string cell;
    for (std::size_t k = 0; k <= column; ++k) std::getline(l, cell, ',');
    steps.push_back(cell);
  }
  ASSERT_EQ(steps.size(), 2u);
  EXPECT_NE(steps[0], steps[1]) << csv;
  // The study's base configuration keeps the Hertz-Mindlin keys the design's levels need.
  EXPECT_NE(read(dir / "out" / "base.toml").find("youngs_modulus"), std::string::npos);
}

}  // namespace
}  // namespace repose::test
