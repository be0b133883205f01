// The radiometry table (RadiometryTable.h): rows by key, ranges and "*", every malformed
// row refused with its line, and a row that matches no cell refused too.
#include "scene/RadiometryTable.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace
{

bool parse(const std::string& text, sr::RadiometryTable& table, std::string& error)
{
  return sr::parseRadiometryTable(text, table, error);
}

TEST(RadiometryTable, RowsRangesAndRest)
{
  sr::RadiometryTable table;
  std::string error;
  ASSERT_TRUE(parse("# header follows\nkey, name, emission, reflectance\n"
                    "0, floor, 0, 0.5 0.4 0.3\n\n2-4, lamp, 3 2 1, 0.1 # lit\n*, rest, 0, 0.7\n",
    table, error))
    << error;
  ASSERT_EQ(table.rows.size(), 3u);
  EXPECT_EQ(table.rows[1].first, 2);
  EXPECT_EQ(table.rows[1].last, 4);
  EXPECT_EQ(table.rows[1].line, 5);
  EXPECT_TRUE(table.rows[2].everythingElse);
  std::vector<double> e, r;
  ASSERT_TRUE(sr::assignRadiometry(table, { 0, 3, 9, 4, 2 }, e, r, error)) << error;
  const std::vector<double> wantE = { 0, 0, 0, 3, 2, 1, 0, 0, 0, 3, 2, 1, 3, 2, 1 };
  const std::vector<double> wantR = { 0.5, 0.4, 0.3, 0.1, 0.1, 0.1, 0.7, 0.7, 0.7, 0.1, 0.1,
    0.1, 0.1, 0.1, 0.1 };
  EXPECT_EQ(e, wantE);
  EXPECT_EQ(r, wantR);
  // Negative keys are keys, not ranges.
  ASSERT_TRUE(parse("-1, a, 1, 0.5\n-3--2, b, 0, 0.5\n", table, error)) << error;
  EXPECT_EQ(table.rows[0].first, -1);
  EXPECT_EQ(table.rows[1].first, -3);
  EXPECT_EQ(table.rows[1].last, -2);
}

TEST(RadiometryTable, MalformedRowsNameTheirLine)
{
  const std::vector<std::pair<std::string, std::string>> bad = {
    { "0, a, 1\n", "line 1: expected 4 fields" },
    { "0, a, 1, 0.5,\n", "line 1: expected 4 fields" },
    { "# c\nx, a, 1, 0.5\n", "line 2: key 'x'" },
    { "1.5, a, 1, 0.5\n", "key '1.5'" },
    { "5-2, a, 1, 0.5\n", "key '5-2'" },
    { "0, a, 1 2, 0.5\n", "emission '1 2'" },
    { "0, a, 1, 0.5 0.5 0.5 0.5\n", "reflectance '0.5 0.5 0.5 0.5'" },
    { "0, a, inf, 0.5\n", "emission 'inf'" },
    { "0, a, -0.1, 0.5\n", "must not be negative" },
    { "0, a, 1, 1\n", "[0, 1)" },
    { "0, a, 1, -0.2\n", "[0, 1)" },
    { "0-5, a, 1, 0.5\n5, b, 1, 0.5\n", "line 2: key 5 overlaps line 1" },
    { "*, a, 1, 0.5\n*, b, 1, 0.5\n", "second '*'" },
    { "", "no rows" },
    { "key, name, emission, reflectance\n", "no rows" },
  };
  for (const auto& [text, message] : bad)
  {
    sr::RadiometryTable table;
    std::string error;
    EXPECT_FALSE(parse(text, table, error)) << text;
    EXPECT_NE(error.find(message), std::string::npos) << text << " -> " << error;
  }
}

TEST(RadiometryTable, MismatchesAreErrors)
{
  sr::RadiometryTable table;
  std::string error;
  ASSERT_TRUE(parse("0, floor, 0, 0.5\n1, lamp, 1, 0.5\n7, ghost, 0, 0.5\n", table, error));
  std::vector<double> e, r;
  // Group 7 is in the table, not in the mesh.
  EXPECT_FALSE(sr::assignRadiometry(table, { 0, 1, 1 }, e, r, error));
  EXPECT_NE(error.find("line 3 ('ghost'): no cell has this key"), std::string::npos) << error;
  // Group 2 is in the mesh, not in the table, and there is no "*" row.
  EXPECT_FALSE(sr::assignRadiometry(table, { 0, 1, 7, 2 }, e, r, error));
  EXPECT_NE(error.find("cell 3 has key 2"), std::string::npos) << error;
}

} // namespace
