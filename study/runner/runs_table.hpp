// DIR/runs.csv, the results of a study, one row per job (run, replicate) in that order, and
// DIR/runs/<job>.csv, one job's row under the same header. This is the one reader and writer of
// both: the runner writes and assembles them, repose merge, repose analyze and the calibration
// read them.
//
//   run,replicate,seed,<factor names>,status,<result columns>,failure
//
// run and replicate are 1-based; the factor columns hold the run's level labels; status is ok or
// failed; the result columns (result.csv's, less wall_time_s, which depends on the scheduling and
// is kept in timing.csv) are empty for a failed job; failure is its reason. Fields are quoted only
// when they must be (study/common/csv.hpp), so a label may hold commas and quotes.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "study/runner/test_kind.hpp"

namespace repose::study {

enum class RunStatus { ok, failed };
const char* to_string(RunStatus status);  // "ok", "failed"

struct RunsRow {
  std::size_t run = 0, replicate = 0;  // 0-based (the file holds them 1-based)
  unsigned long seed = 0;
  std::vector<std::string> levels;  // the level label of each factor
  RunStatus status = RunStatus::ok;
  std::vector<std::string> results;  // one per result column, as written (empty when failed)
  std::string failure;               // why it failed (empty when ok)
};

struct RunsTable {
  std::vector<std::string> factors;  // factor names, in the design's order
  std::vector<std::string>
      result_columns;  // recorded_result_columns(test) when written by this build
  std::vector<RunsRow> rows;
  std::vector<std::size_t> lines;  // the line each row starts on in the file read (else empty)

  // The position of a result column, or none.
  std::optional<std::size_t> result_column(const std::string& name) const;
};

// The result columns a job of the test records: its result.csv's less wall_time_s.
std::vector<std::string> recorded_result_columns(TestKind test = TestKind::aor);

// The header line, without its line end.
std::string runs_csv_header(const std::vector<std::string>& factors, TestKind test = TestKind::aor);
// One row as written, ending in "\n"; the row's results are in recorded_result_columns() order.
std::string runs_csv_row(const RunsRow& row);
// A whole table: header (the table's factors and result columns), then the rows in its order.
std::string runs_csv_text(const RunsTable& table);

// Reads a table; every error throws ConfigError naming file, line and column: malformed quoting
// "PATH:LINE:COLUMN: ..." (the column in characters), a header not of this form "PATH:1: ...",
// a row with another number of fields "PATH:LINE: ...", an unreadable run, replicate, seed or
// status "PATH:LINE: column N (status): ...".
RunsTable parse_runs_csv(const std::string& text, const std::string& path);
// parse_runs_csv of a file; a missing file throws ConfigError "PATH: cannot open it".
RunsTable read_runs_csv(const std::string& path);
// One row without its header (runs_csv_row's text, e.g. from an MPI rank), of this build's
// result columns of the test.
RunsRow parse_runs_row(const std::string& text, const std::string& where,
                       TestKind test = TestKind::aor);

}  // namespace repose::study
