// The CSV dialect (study/common/csv.hpp) and the runs table on it (study/runner/runs_table.hpp):
// quoting only when needed, embedded quotes, commas and line breaks read back equal, malformed
// input refused with file, line and column.
#include <gtest/gtest.h>

#include "study/common/config_error.hpp"
#include "study/common/csv.hpp"
#include "study/runner/runs_table.hpp"

namespace repose::test {
namespace {

std::string error_of(const std::string& text) {
  try {
    study::parse_csv(text, "t.csv");
  } catch (const study::ConfigError& e) {
    return e.what();
  }
  return "accepted";
}

TEST(Csv, FieldsAreQuotedOnlyWhenTheyMustBe) {
  EXPECT_EQ(study::csv_field("aor_mean_deg"), "aor_mean_deg");
  EXPECT_EQ(study::csv_field("0.3"), "0.3");
  EXPECT_EQ(study::csv_field(""), "");
  EXPECT_EQ(study::csv_field("20-40 um, sieved"), "\"20-40 um, sieved\"");
  EXPECT_EQ(study::csv_field("the \"fine\" cut"), "\"the \"\"fine\"\" cut\"");
  EXPECT_EQ(study::csv_field("two\nlines"), "\"two\nlines\"");
  EXPECT_EQ(study::csv_record({"a", "b,c", ""}), "a,\"b,c\",");
}

TEST(Csv, WhatIsWrittenReadsBackEqual) {
  const std::vector<std::string> fields = {"plain",      "a, b", "say \"hi\"", "",
                                           "two\nlines", "\"",   ",",          "crlf\r\n"};
  const std::string text = study::csv_record(fields) + "\n" + study::csv_record({"x"}) + "\n";
  const std::vector<study::CsvRecord> records = study::parse_csv(text, "t.csv");
  ASSERT_EQ(records.size(), 2u);
  EXPECT_EQ(records[0].fields, fields);
  EXPECT_EQ(records[0].line, 1u);
  EXPECT_EQ(records[1].line, 4u);  // the quoted line breaks of record 1 count
  EXPECT_EQ(records[1].fields, std::vector<std::string>{"x"});
}

TEST(Csv, LineEndsBlankLinesAndEmptyFields) {
  const std::vector<study::CsvRecord> r = study::parse_csv("a,b\r\n\r\n,\n1,\"\"", "t.csv");
  ASSERT_EQ(r.size(), 3u);
  EXPECT_EQ(r[0].fields, (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(r[1].line, 3u);
  EXPECT_EQ(r[1].fields, (std::vector<std::string>{"", ""}));
  EXPECT_EQ(r[2].fields, (std::vector<std::string>{"1", ""}));  // no line end at the end
  EXPECT_TRUE(study::parse_csv("", "t.csv").empty());
}

TEST(Csv, MalformedQuotingIsRefusedWithFileLineAndColumn) {
  EXPECT_EQ(error_of("a,b\n1,\"open\n"), "t.csv:3:1: a quoted field is not closed (a missing \")");
  EXPECT_EQ(error_of("a,b\n1,\"x\"y\n"),
            "t.csv:2:6: text after the closing quote of a field (quotes inside a field are "
            "doubled: \"\")");
  EXPECT_EQ(error_of("a,b\n1,x\"y\n"),
            "t.csv:2:4: a quote inside an unquoted field (quote the whole field)");
  EXPECT_THROW(study::read_csv_file("/nonexistent/t.csv"), study::ConfigError);
}

TEST(RunsTable, ARowRoundTripsAndBadRowsNameTheirPlace) {
  study::RunsRow row;
  row.run = 2;
  row.replicate = 1;
  row.seed = 4242;
  row.levels = {"20-40 um, sieved", "failed"};
  row.status = study::RunStatus::failed;
  row.results.assign(study::recorded_result_columns().size(), "");
  row.failure = "numerical blow-up in the settle phase at step 12, \"speed\" above the limit";
  study::RunsTable table;
  table.factors = {"size", "grade"};
  table.result_columns = study::recorded_result_columns();
  table.rows = {row};
  const std::string text = study::runs_csv_text(table);
  EXPECT_EQ(text.rfind("run,replicate,seed,size,grade,status,", 0), 0u) << text;
  EXPECT_NE(text.find("\n3,2,4242,\"20-40 um, sieved\",failed,failed,"), std::string::npos) << text;
  const study::RunsTable back = study::parse_runs_csv(text, "runs.csv");
  EXPECT_EQ(back.factors, table.factors);
  ASSERT_EQ(back.rows.size(), 1u);
  EXPECT_EQ(back.rows[0].run, 2u);
  EXPECT_EQ(back.rows[0].seed, 4242u);
  EXPECT_EQ(back.rows[0].levels, row.levels);
  EXPECT_EQ(back.rows[0].status, study::RunStatus::failed);
  EXPECT_EQ(back.rows[0].failure, row.failure);
  EXPECT_EQ(back.lines, std::vector<std::size_t>{2});
  EXPECT_EQ(study::runs_csv_text(back), text);

  const std::string header = study::runs_csv_header(table.factors) + "\n";
  auto error_of_row = [&header](const std::string& line) -> std::string {
    try {
      study::parse_runs_csv(header + line, "runs.csv");
    } catch (const study::ConfigError& e) {
      return e.what();
    }
    return "accepted";
  };
  const std::string good = study::runs_csv_row(row);
  const std::string tail = good.substr(good.find(",4242,"));
  EXPECT_NE(error_of_row("0,2" + tail).find("runs.csv:2: column 1 (run): run '0'"),
            std::string::npos);
  EXPECT_NE(error_of_row("3,2,-1" + tail.substr(5)).find("runs.csv:2: column 3 (seed)"),
            std::string::npos);
  std::string done = good;
  done.replace(done.find(",failed,failed,"), 15, ",failed,done,");
  EXPECT_NE(error_of_row(done).find("runs.csv:2: column 6 (status): status 'done' is neither"),
            std::string::npos)
      << error_of_row(done);
  EXPECT_NE(error_of_row("3,2,4242\n").find("runs.csv:2: 3 fields, the header has"),
            std::string::npos);
  try {
    study::parse_runs_csv("run,seed,status,failure\n", "runs.csv");
    FAIL() << "a header without replicate was accepted";
  } catch (const study::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("runs.csv:1: the header is not"), std::string::npos);
  }
}

}  // namespace
}  // namespace repose::test
