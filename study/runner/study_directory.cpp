#include "study/runner/study_directory.hpp"

#include <cstdio>
#include <fstream>
#include <optional>
#include <sstream>

#include "engine/fnv1a.hpp"
#include "study/common/atomic_file.hpp"
#include "study/common/config_error.hpp"
#include "study/runner/study_runner.hpp"

namespace repose::study {

namespace fs = std::filesystem;

std::string job_name(std::size_t run, std::size_t replicate) {
  char name[64];
  std::snprintf(name, sizeof name, "run_%04zu_rep_%02zu", run + 1, replicate + 1);
  return name;
}

std::string read_text_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string study_fingerprint(const StudyDesign& d) {
  std::string text = "study " + d.name + "\narray " + d.array.name + "\n";
  if (d.test != TestKind::aor) text += std::string("test ") + to_string(d.test) + "\n";
  for (std::size_t r = 0; r < d.array.runs(); ++r) {
    for (std::size_t q = 0; q < d.replicates; ++q) {
      text += "job " + job_name(r, q) + "\n" + to_toml(d.run_config(r, q), "");
    }
  }
  engine::Fnv1a h;
  h.mix(text);
  const std::string hex = h.hex();
  return std::string("# Identifies the design and configuration these results belong to.\n") +
         "study = " + d.name + "\njobs = " + std::to_string(d.array.runs() * d.replicates) +
         "\nfingerprint = " + hex + "\n";
}

std::string StudyDirectory::shard_tag() const {
  return sharded() ? "shard " + std::to_string(shard) + "/" + std::to_string(shards)
                   : std::string();
}

namespace {

// DIR/shard.txt of a shard.
std::string shard_text(const StudyDirectory& s) {
  return s.sharded() ? "shard = " + s.shard_tag().substr(6) + "\n" : "";
}

// Why a directory that already holds results cannot take this session: another study's
// results, or another shard of this one (nullopt: it can).
std::optional<std::string> another_study(const StudyDirectory& s, const std::string& print) {
  if (!fs::exists(s.dir / "fingerprint.txt")) return std::nullopt;
  if (read_text_file(s.dir / "fingerprint.txt") != print) {
    return s.out_dir +
           " holds the results of a different design or "
           "configuration (fingerprint.txt differs); use another --out or remove it";
  }
  const bool has_shard = fs::exists(s.dir / "shard.txt");
  if (has_shard != s.sharded() ||
      (s.sharded() && read_text_file(s.dir / "shard.txt") != shard_text(s))) {
    return s.out_dir + " holds " +
           (has_shard ? "another shard of the study (shard.txt)"
                      : std::string("a whole study's results")) +
           "; use another --out";
  }
  return std::nullopt;
}

// DIR as given, or the default of the study or its shard.
StudyDirectory locate(const StudyDesign& d, const std::string& out_dir, std::size_t shard,
                      std::size_t shards) {
  StudyDirectory s;
  s.shard = shard;
  s.shards = shards;
  s.out_dir = !out_dir.empty() ? out_dir
              : s.sharded()    ? "results/" + d.name + "_shard_" + std::to_string(shard) + "_of_" +
                                  std::to_string(shards)
                            : "results/" + d.name;
  s.dir = s.out_dir;
  s.runs_dir = s.dir / "runs";
  return s;
}

// Temporary files of jobs interrupted while being written, and checkpoints of finished jobs
// (killed between writing the result and removing the checkpoint).
void remove_leftovers(const fs::path& runs_dir) {
  for (const auto& entry : fs::directory_iterator(runs_dir)) {
    const fs::path& path = entry.path();
    if (path.filename().string().find(".tmp") != std::string::npos) fs::remove(entry);
    if (path.extension() == ".checkpoint" && fs::exists(fs::path(path).replace_extension(".csv"))) {
      fs::remove(entry);
    }
  }
}

// The study's description, written when it is new or changed (a resume writes nothing here).
void describe(const fs::path& path, const std::string& text) {
  if (!fs::exists(path) || read_text_file(path) != text) {
    write_file_atomically(path.string(), text);
  }
}

}  // namespace

std::optional<std::string> study_directory_conflict(const StudyDesign& design,
                                                    const std::string& out_dir, std::size_t shard,
                                                    std::size_t shards) {
  const StudyDirectory s = locate(design, out_dir, shard, shards);
  return another_study(s, study_fingerprint(design));
}

StudyDirectory prepare_study_directory(const StudyDesign& d, const std::string& out_dir,
                                       std::size_t shard, std::size_t shards) {
  const StudyDirectory s = locate(d, out_dir, shard, shards);
  const std::string print = study_fingerprint(d);
  if (const auto problem = another_study(s, print)) throw ConfigError(*problem);
  std::error_code error;
  fs::create_directories(s.runs_dir, error);
  if (error) {
    throw std::runtime_error("cannot create the results directory " + s.runs_dir.string() + ": " +
                             error.message());
  }
  if (s.sharded()) write_file_atomically((s.dir / "shard.txt").string(), shard_text(s));
  remove_leftovers(s.runs_dir);
  describe(s.dir / "fingerprint.txt", print);
  describe(s.dir / "design.toml", read_text_file(d.path));
  describe(s.dir / "base.toml",
           to_toml(d.base, "# The base configuration of study " + d.name + " (" + d.base_path +
                               "), every key resolved\n"));
  describe(s.dir / "plan.txt", describe_plan(d) + "\n" + dry_run_table(d));
  return s;
}

}  // namespace repose::study
