#pragma once
// Reading back what `isc match` writes as CSV: the header a,b,cost, then
// one pair of input vertex ids and its cost per line.

#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

namespace isc::test {

struct MatchRow {
  int a, b;
  double cost;
};

/// The rows of a match CSV; a wrong header or a malformed line is a test failure.
inline std::vector<MatchRow> read_match_csv(const std::string& text) {
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "a,b,cost");
  std::vector<MatchRow> rows;
  while (std::getline(in, line)) {
    MatchRow r{};
    char c1 = 0, c2 = 0;
    std::istringstream l(line);
    l >> r.a >> c1 >> r.b >> c2 >> r.cost;
    EXPECT_TRUE(l && c1 == ',' && c2 == ',') << line;
    rows.push_back(r);
  }
  return rows;
}

}  // namespace isc::test
