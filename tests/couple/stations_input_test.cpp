// The STATIONS.csv reader of aerocouple fit (couple/detail/stations_input.hpp): comments and blank
// lines are skipped, line numbers kept, and every refusal names file, line and column.
#include "couple/detail/stations_input.hpp"

#include <gtest/gtest.h>

#include <sstream>
#include <stdexcept>
#include <string>

namespace {

couple::detail::StationsInput Read(const std::string& text) {
  std::istringstream in(text);
  return couple::detail::ReadStationsInput(in, "S.csv");
}

std::string Refusal(const std::string& text) {
  try {
    Read(text);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "accepted";
}

TEST(StationsInput, SkipsCommentsAndBlankLinesAndKeepsLineNumbers) {
  const auto s = Read("# a drawing\nx,r  # header\n\n0, 0\n  0.25 ,0.05   # a note\n#\n1,0.05\n");
  ASSERT_EQ(s.stations.size(), 3u);
  EXPECT_EQ(s.stations[1].x(), 0.25);
  EXPECT_EQ(s.stations[1].y(), 0.05);
  EXPECT_EQ(s.lines[0], 4);
  EXPECT_EQ(s.lines[1], 5);
  EXPECT_EQ(s.lines[2], 7);
}

TEST(StationsInput, NamesFileLineAndColumnOfEveryRefusal) {
  EXPECT_EQ(Refusal(""), "S.csv: empty file; expected the header 'x,r' and stations");
  EXPECT_EQ(Refusal("x,r,r\n"), "S.csv:1:1: expected the header 'x,r', found 'x,r,r'");
  EXPECT_EQ(Refusal("r,x\n0,0\n"), "S.csv:1:1: expected the header 'x,r', found 'r,x'");
  EXPECT_EQ(Refusal("x,r\n0,0,1\n"), "S.csv:2:5: expected 2 columns (x,r), found 3");
  EXPECT_EQ(Refusal("x,r\n0,\n"), "S.csv:2:3: column r is empty");
  EXPECT_EQ(Refusal("x,r\n0,1e400\n"), "S.csv:2:3: column r: '1e400' is not a finite number");
  EXPECT_EQ(Refusal("x,r\nnan,1\n"), "S.csv:2:1: column x: 'nan' is not a finite number");
  EXPECT_EQ(Refusal("x,r\n0.1m,1\n"), "S.csv:2:1: column x: '0.1m' is not a finite number");
}

TEST(StationsInput, SaysWhenTheFileCannotBeOpened) {
  try {
    couple::detail::ReadStationsInput(std::filesystem::path("/nonexistent/S.csv"));
    ADD_FAILURE() << "accepted a missing file";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "/nonexistent/S.csv: cannot open the file");
  }
}

}  // namespace
