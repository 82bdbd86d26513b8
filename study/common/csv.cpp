#include "study/common/csv.hpp"

#include <fstream>
#include <sstream>

#include "study/common/config_error.hpp"

namespace repose::study {

std::string csv_record(const std::vector<std::string>& fields) {
  std::string out;
  for (std::size_t i = 0; i < fields.size(); ++i) {
    if (i) out += ',';
    out += csv_field(fields[i]);
  }
  return out;
}

namespace {

// The reader's place in the text, for the records' lines and the errors' positions.
class CsvCursor {
 public:
  CsvCursor(const std::string& text, const std::string& path) : text_(text), path_(path) {}

  bool at_end() const { return i_ >= text_.size(); }
  char peek(std::size_t ahead = 0) const {
    return i_ + ahead < text_.size() ? text_[i_ + ahead] : '\0';
  }
  char take() {
    const char c = text_[i_++];
    if (c == '\n') {
      ++line_;
      column_ = 1;
    } else {
      ++column_;
    }
    return c;
  }
  // At "\n" or "\r\n".
  bool at_line_end() const { return peek() == '\n' || (peek() == '\r' && peek(1) == '\n'); }
  void take_line_end() {
    if (peek() == '\r') take();
    take();
  }
  std::size_t line() const { return line_; }
  [[noreturn]] void fail(const std::string& what) const {
    throw ConfigError(path_ + ":" + std::to_string(line_) + ":" + std::to_string(column_) + ": " +
                      what);
  }

 private:
  const std::string& text_;
  const std::string& path_;
  std::size_t i_ = 0, line_ = 1, column_ = 1;
};

// A quoted field, from its opening quote to just past its closing one.
std::string quoted_field(CsvCursor& in) {
  in.take();  // the opening quote
  std::string field;
  for (;;) {
    if (in.at_end()) in.fail("a quoted field is not closed (a missing \")");
    const char c = in.take();
    if (c != '"') {
      field += c;
    } else if (in.peek() == '"') {
      field += in.take();  // "" stands for one quote
    } else {
      break;
    }
  }
  if (!in.at_end() && in.peek() != ',' && !in.at_line_end()) {
    in.fail("text after the closing quote of a field (quotes inside a field are doubled: \"\")");
  }
  return field;
}

std::string plain_field(CsvCursor& in) {
  std::string field;
  while (!in.at_end() && in.peek() != ',' && !in.at_line_end()) {
    if (in.peek() == '"') in.fail("a quote inside an unquoted field (quote the whole field)");
    field += in.take();
  }
  return field;
}

}  // namespace

std::vector<CsvRecord> parse_csv(const std::string& text, const std::string& path) {
  std::vector<CsvRecord> records;
  CsvCursor in(text, path);
  while (!in.at_end()) {
    if (in.at_line_end()) {  // a blank line
      in.take_line_end();
      continue;
    }
    CsvRecord record;
    record.line = in.line();
    for (;;) {
      record.fields.push_back(in.peek() == '"' ? quoted_field(in) : plain_field(in));
      if (in.peek() != ',') break;
      in.take();
    }
    if (!in.at_end()) in.take_line_end();
    records.push_back(std::move(record));
  }
  return records;
}

std::vector<CsvRecord> read_csv_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path + ": cannot open it");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_csv(text.str(), path);
}

}  // namespace repose::study
