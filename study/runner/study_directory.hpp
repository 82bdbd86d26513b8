// A study's results directory: DIR/fingerprint.txt says which design and configuration its
// results belong to (another study's directory is refused), DIR/shard.txt which shard it holds,
// DIR/design.toml, base.toml and plan.txt describe the study, DIR/runs/<job>.csv and .time hold
// each finished job, DIR/runs/<job>.checkpoint each running one.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "study/runner/design.hpp"

namespace repose::study {

// "run_0001_rep_01" for run 0, replicate 0: the name of a job's files under DIR/runs/.
std::string job_name(std::size_t run, std::size_t replicate);

// DIR/fingerprint.txt of a study: a hash of every job's effective configuration, seed and levels.
std::string study_fingerprint(const StudyDesign& design);

// The bytes of a file (empty when it cannot be read).
std::string read_text_file(const std::filesystem::path& path);

struct StudyDirectory {
  std::string out_dir;  // as given, or the default
  std::filesystem::path dir, runs_dir;
  std::size_t shard = 0, shards = 0;  // 0: the whole study
  bool sharded() const { return shards > 0; }
  std::string shard_tag() const;  // "shard K/N", or empty
};

// Why prepare_study_directory would refuse DIR (another study, another shard), without touching
// it (--dry-run warns with it); nullopt when it would not.
std::optional<std::string> study_directory_conflict(const StudyDesign& design,
                                                    const std::string& out_dir, std::size_t shard,
                                                    std::size_t shards);

// Makes DIR ready for a session: refuses one that holds another study or another shard (throws
// ConfigError), creates DIR/runs (std::runtime_error when it cannot), removes what an earlier
// session left half written, and writes the description files when they are new or changed.
StudyDirectory prepare_study_directory(const StudyDesign& design, const std::string& out_dir,
                                       std::size_t shard, std::size_t shards);

}  // namespace repose::study
