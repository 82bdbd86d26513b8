// The CSV dialect of Repose's outputs (RFC 4180): comma-separated, a field quoted when it holds a
// comma, a quote or a line break, quotes doubled inside; a quoted field may span lines.
#pragma once

#include <string>
#include <vector>

namespace repose::study {

// A field as written: quoted only when it must be.
inline std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

// Fields joined into one record, without the line end.
std::string csv_record(const std::vector<std::string>& fields);

// One record of a CSV text and the line (1-based) it starts on.
struct CsvRecord {
  std::size_t line = 0;
  std::vector<std::string> fields;
};

// Every record of `text`, unquoted; a line end is "\n" or "\r\n", and blank lines (outside quotes)
// are skipped. Malformed quoting (text after a closing quote, a quote inside an unquoted field,
// an unterminated quoted field) throws ConfigError naming where: "PATH:LINE:COLUMN: ...".
std::vector<CsvRecord> parse_csv(const std::string& text, const std::string& path);

// parse_csv of a file's contents; a file that cannot be opened throws ConfigError
// "PATH: cannot open it".
std::vector<CsvRecord> read_csv_file(const std::string& path);

}  // namespace repose::study
