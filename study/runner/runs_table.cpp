#include "study/runner/runs_table.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdlib>

#include "study/aor/aor_output.hpp"
#include "study/common/config_error.hpp"
#include "study/common/csv.hpp"

namespace repose::study {

namespace {

// Columns before the factors (run, replicate, seed) and around the results (status, failure).
constexpr std::size_t kLeadingColumns = 3;

// "PATH:LINE" of a record.
std::string where(const std::string& path, const CsvRecord& record) {
  return path + ":" + std::to_string(record.line);
}
// "PATH:LINE: column N (name)" of field `field` (0-based) of a record.
std::string where(const std::string& path, const CsvRecord& record, std::size_t field,
                  const char* name) {
  return where(path, record) + ": column " + std::to_string(field + 1) + " (" + name + ")";
}

unsigned long whole_number(const std::string& text, const std::string& at, const char* what,
                           unsigned long least) {
  char* end = nullptr;
  errno = 0;
  const unsigned long v = std::strtoul(text.c_str(), &end, 10);
  if (text.empty() || text[0] == '-' || text[0] == '+' || *end != '\0' || errno != 0 || v < least) {
    throw ConfigError(at + ": " + what + " '" + text + "' is not a whole number" +
                      (least > 0 ? " from " + std::to_string(least) : std::string()));
  }
  return v;
}

RunStatus parse_status(const std::string& text, const std::string& at) {
  if (text == "ok") return RunStatus::ok;
  if (text == "failed") return RunStatus::failed;
  throw ConfigError(at + ": status '" + text + "' is neither ok nor failed");
}

// A row of `factors` factor columns and `results` result columns.
RunsRow row_from(const CsvRecord& record, std::size_t factors, std::size_t results,
                 const std::string& path) {
  const std::vector<std::string>& v = record.fields;
  const std::size_t expected = kLeadingColumns + factors + 1 + results + 1;
  if (v.size() != expected) {
    throw ConfigError(where(path, record) + ": " + std::to_string(v.size()) +
                      " fields, the header has " + std::to_string(expected));
  }
  RunsRow row;
  row.run = whole_number(v[0], where(path, record, 0, "run"), "run", 1) - 1;
  row.replicate = whole_number(v[1], where(path, record, 1, "replicate"), "replicate", 1) - 1;
  row.seed = whole_number(v[2], where(path, record, 2, "seed"), "seed", 0);
  row.levels.assign(v.begin() + kLeadingColumns, v.begin() + kLeadingColumns + factors);
  const std::size_t status_at = kLeadingColumns + factors;
  row.status = parse_status(v[status_at], where(path, record, status_at, "status"));
  row.results.assign(v.begin() + status_at + 1, v.end() - 1);
  row.failure = v.back();
  return row;
}

}  // namespace

const char* to_string(RunStatus status) {
  return status == RunStatus::ok ? "ok" : "failed";
}

std::optional<std::size_t> RunsTable::result_column(const std::string& name) const {
  const auto it = std::find(result_columns.begin(), result_columns.end(), name);
  if (it == result_columns.end()) return std::nullopt;
  return static_cast<std::size_t>(it - result_columns.begin());
}

std::vector<std::string> recorded_result_columns(TestKind test) {
  std::vector<std::string> columns;
  for (const std::string& c : test_result_columns(test)) {
    if (c != "wall_time_s") columns.push_back(c);  // scheduling-dependent: kept in timing.csv
  }
  return columns;
}

namespace {

std::string header_of(const std::vector<std::string>& factors,
                      const std::vector<std::string>& results) {
  std::vector<std::string> header = {"run", "replicate", "seed"};
  header.insert(header.end(), factors.begin(), factors.end());
  header.emplace_back("status");
  header.insert(header.end(), results.begin(), results.end());
  header.emplace_back("failure");
  return csv_record(header);
}

}  // namespace

std::string runs_csv_header(const std::vector<std::string>& factors, TestKind test) {
  return header_of(factors, recorded_result_columns(test));
}

std::string runs_csv_row(const RunsRow& row) {
  std::vector<std::string> fields = {std::to_string(row.run + 1), std::to_string(row.replicate + 1),
                                     std::to_string(row.seed)};
  fields.insert(fields.end(), row.levels.begin(), row.levels.end());
  fields.emplace_back(to_string(row.status));
  fields.insert(fields.end(), row.results.begin(), row.results.end());
  fields.push_back(row.failure);
  return csv_record(fields) + "\n";
}

std::string runs_csv_text(const RunsTable& table) {
  std::string text = header_of(table.factors, table.result_columns) + "\n";
  for (const RunsRow& row : table.rows) text += runs_csv_row(row);
  return text;
}

namespace {

RunsTable table_from(const std::vector<CsvRecord>& records, const std::string& path) {
  if (records.empty()) throw ConfigError(path + ": empty (no header)");
  const CsvRecord& head = records.front();
  const std::vector<std::string>& h = head.fields;
  const auto status = std::find(h.begin(), h.end(), "status");
  if (h.size() < kLeadingColumns + 2 || h[0] != "run" || h[1] != "replicate" || h[2] != "seed" ||
      status == h.end() || h.back() != "failure" || status + 1 >= h.end()) {
    throw ConfigError(where(path, head) +
                      ": the header is not run,replicate,seed,<factors>,status,<results>,failure");
  }
  RunsTable table;
  table.factors.assign(h.begin() + kLeadingColumns, status);
  table.result_columns.assign(status + 1, h.end() - 1);
  for (std::size_t i = 1; i < records.size(); ++i) {
    table.rows.push_back(
        row_from(records[i], table.factors.size(), table.result_columns.size(), path));
    table.lines.push_back(records[i].line);
  }
  return table;
}

}  // namespace

RunsTable parse_runs_csv(const std::string& text, const std::string& path) {
  return table_from(parse_csv(text, path), path);
}

RunsTable read_runs_csv(const std::string& path) {
  return table_from(read_csv_file(path), path);
}

RunsRow parse_runs_row(const std::string& text, const std::string& where_from, TestKind test) {
  const std::vector<CsvRecord> records = parse_csv(text, where_from);
  const std::size_t results = recorded_result_columns(test).size();
  const std::size_t fixed = kLeadingColumns + 1 + results + 1;
  if (records.size() != 1 || records[0].fields.size() < fixed) {
    throw ConfigError(where_from + ": not one runs.csv row");
  }
  return row_from(records[0], records[0].fields.size() - fixed, results, where_from);
}

}  // namespace repose::study
