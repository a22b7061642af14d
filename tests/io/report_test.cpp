// Report text: the number formats for people, reports and CSV; the header every report
// starts with; and the tuning status, which people read once (it was printed twice,
// "tuning optimal: optimal: ..."), whatever the tuner's message starts with.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "io/format.h"
#include "io/report.h"
#include "io/tuning_report.h"

namespace rgeso::io {
namespace {

TEST(Format, NumbersForPeopleReportsAndCsv) {
  EXPECT_EQ(format_number(712.19), "712.19");
  EXPECT_EQ(format_number(-10.849, "%.2f"), "-10.85");
  EXPECT_EQ(format_number(INFINITY), "inf");
  EXPECT_EQ(format_number(-INFINITY, "%.2f"), "-inf");
  EXPECT_EQ(format_number(NAN, "%.2f dB"), "nan");
  EXPECT_EQ(number_or_null(2.5), json(2.5));
  EXPECT_TRUE(number_or_null(NAN).is_null());
  EXPECT_TRUE(number_or_null(-INFINITY).is_null());
  EXPECT_EQ(csv_number(1.0 / 3.0), "0.3333333333");
  EXPECT_EQ(csv_number(-INFINITY), "-inf");
  EXPECT_EQ(csv_number(NAN), "nan");
}

TEST(Report, HeaderKeys) {
  const json h = report_header("margins", "configs/vcm_paper.json");
  EXPECT_EQ(h["tool"]["name"], "rgeso-tune");
  EXPECT_EQ(h["tool"]["version"], RGESO_VERSION_STRING);
  EXPECT_EQ(h["command"], "margins");
  EXPECT_EQ(h["config"], "configs/vcm_paper.json");
  EXPECT_EQ(h.size(), 3u);
}

// compare --methods on stdout: both responses at each w_i, each column named. Oracle: the
// rows' own numbers, printed to two decimals, in the column under its header.
TEST(MethodRowsSummary, PrintsBothResponsesUnderTheirNames) {
  comparison::Row a, b;
  a.method = "RGESO";
  a.output_db = {-93.41, -82.57};
  a.input_db = {-99.99, -100.1};
  b.method = "DOB";
  b.output_db = {-40.5, -30.25};
  b.input_db = {-600, -600};
  const std::string text = method_rows_summary({a, b});
  std::istringstream lines(text);
  std::string header, row_a, row_b;
  std::getline(lines, header);
  std::getline(lines, row_a);
  std::getline(lines, row_b);
  const std::size_t out_col = header.find("output-disturbance response at w_i (dB)");
  const std::size_t in_col = header.find("input-disturbance attenuation at w_i (dB)");
  ASSERT_NE(out_col, std::string::npos) << header;
  ASSERT_NE(in_col, std::string::npos) << header;
  ASSERT_LT(out_col, in_col);
  auto numbers_at = [](const std::string& row, std::size_t col) {
    std::istringstream s(row.substr(col));
    double x = 0, y = 0;
    s >> x >> y;
    return std::pair{x, y};
  };
  EXPECT_EQ(numbers_at(row_a, out_col), (std::pair{-93.41, -82.57})) << text;
  EXPECT_EQ(numbers_at(row_a, in_col), (std::pair{-99.99, -100.1})) << text;
  EXPECT_EQ(numbers_at(row_b, out_col), (std::pair{-40.5, -30.25})) << text;
  EXPECT_EQ(numbers_at(row_b, in_col), (std::pair{-600.0, -600.0})) << text;
}

TEST(TuningReport, StatusAppearsOnce) {
  for (const auto& [status, text] : {std::pair{tuning::Status::optimal, std::string("optimal")},
                                     std::pair{tuning::Status::infeasible, std::string("infeasible")},
                                     std::pair{tuning::Status::failed, std::string("failed")}}) {
    tuning::Result r;
    r.status = status;
    // The tuner's message names its status first; another message is kept whole.
    for (const std::string& what : {text + ": omega_o = 712.19 rad/s", std::string("omega_o = 712.19 rad/s")}) {
      r.message = what;
      EXPECT_EQ(tuning_outcome(r), "omega_o = 712.19 rad/s") << what;
      const std::string line = tuning_summary(r);
      EXPECT_EQ(line, "tuning " + text + ": omega_o = 712.19 rad/s\n");
      const std::string md = tuning_markdown(r), status_line = "Status: **" + text + "**: omega_o = 712.19 rad/s.\n";
      const std::size_t at = md.find(status_line);
      EXPECT_NE(at, std::string::npos) << md;
      EXPECT_EQ(md.find(text), at + 10) << md;  // the first mention, and the only one
      EXPECT_EQ(md.find(text, at + 10 + text.size()), std::string::npos) << md;
    }
  }
  // Only a leading status word is dropped.
  tuning::Result r;
  r.status = tuning::Status::optimal;
  r.message = "near-optimal: x";
  EXPECT_EQ(tuning_outcome(r), "near-optimal: x");
}

}  // namespace
}  // namespace rgeso::io
