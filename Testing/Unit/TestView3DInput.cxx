// View3D input files (View3DInput.h): a small enclosure read right, comments, blank
// lines and the end marker, obstructions, names, and every bad input refused with the
// number of its line.
#include "scene/View3DInput.h"

#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace
{

// A closed 2 x 1 x 1 box, every face turned inward (counter-clockwise seen from inside).
const char* const Box = R"(T  box of two cubes
C  eps=1e-5 encl=1 maxU=8 list=0
F  3
!  n   x   y   z
V  1   0   0   0
V  2   2   0   0
V  3   2   1   0
V  4   0   1   0
V  5   0   0   1
V  6   2   0   1
V  7   2   1   1
V  8   0   1   1
!  n  v1 v2 v3 v4 base cmb emit name
S  1   1  2  3  4   0   0  0.9  floor
S  2   5  8  7  6   0   0  0.8  ceiling
S  3   1  5  6  2   0   0  0.7  south
S  4   4  3  7  8   0   0  0.6  north
S  5   1  4  8  5   0   0  0.5  west
S  6   2  6  7  3   0   0  1    east
End of data
this line is after the end and never read
)";

sr::View3DInput parsed(const std::string& text)
{
  sr::View3DInput input;
  std::string error;
  EXPECT_TRUE(sr::parseView3DInput(text, input, error)) << error;
  return input;
}

TEST(View3DInput, SmallEnclosure)
{
  const sr::View3DInput in = parsed(Box);
  EXPECT_EQ(in.title, "box of two cubes");
  EXPECT_DOUBLE_EQ(in.eps, 1e-5);
  EXPECT_EQ(in.enclosure, 1);
  const std::vector<std::pair<std::string, std::string>> control = { { "eps", "1e-5" },
    { "encl", "1" }, { "maxU", "8" }, { "list", "0" } };
  EXPECT_EQ(in.control, control);
  ASSERT_EQ(in.vertices.size(), 8u);
  EXPECT_EQ(in.vertices.at(7), sr::Vec3(2, 1, 1));
  ASSERT_EQ(in.surfaces.size(), 6u);
  const sr::View3DSurface& north = in.surfaces[3];
  EXPECT_EQ(north.number, 4);
  EXPECT_EQ(north.vertices, (std::vector<int>{ 4, 3, 7, 8 }));
  EXPECT_EQ(north.name, "north");
  EXPECT_DOUBLE_EQ(north.emissivity, 0.6);
  EXPECT_EQ(north.base, 0);
  EXPECT_EQ(north.combine, 0);
  EXPECT_FALSE(north.obstruction);
  EXPECT_EQ(north.line, 17);
  EXPECT_DOUBLE_EQ(in.surfaces[5].emissivity, 1.0); // 1 is allowed: (0, 1]
}

TEST(View3DInput, DefaultsWithoutControlLine)
{
  const sr::View3DInput in = parsed("V 1 0 0 0\nV 2 1 0 0\nV 3 0 1 0\nS 1 1 2 3 0 0 0 0.5 t\n");
  EXPECT_EQ(in.title, "");
  EXPECT_DOUBLE_EQ(in.eps, 1e-4);
  EXPECT_EQ(in.enclosure, 0);
  EXPECT_TRUE(in.control.empty());
  ASSERT_EQ(in.surfaces.size(), 1u);
  EXPECT_EQ(in.surfaces[0].vertices, (std::vector<int>{ 1, 2, 3 }));
}

TEST(View3DInput, CommentsBlankLinesAndSpelling)
{
  // '!' and '/' comments, alone or after the data; blank lines, tabs, CR LF endings,
  // lower-case letters, "name = value, ..." controls, the '*' end; the last title wins.
  const std::string text = "t first title\r\n"
                           "T   second title  \r\n"
                           "\r\n"
                           "/ a slash comment\r\n"
                           "c eps = 2e-3, encl = 0  ! closed? no\r\n"
                           "\t\r\n"
                           "v 10\t0 0 0   / origin\r\n"
                           "v 20 3 0 0\r\n"
                           "   ! indented comment\r\n"
                           "v 30 0 4 0\r\n"
                           "s 7 10 20 30 0 0 0 0.25 tri   ! a triangle, v4 = 0\r\n"
                           "*\r\n"
                           "S 8 garbage after the end\r\n";
  const sr::View3DInput in = parsed(text);
  EXPECT_EQ(in.title, "second title");
  EXPECT_DOUBLE_EQ(in.eps, 2e-3);
  EXPECT_EQ(in.enclosure, 0);
  EXPECT_EQ(in.control.size(), 2u);
  ASSERT_EQ(in.surfaces.size(), 1u);
  EXPECT_EQ(in.surfaces[0].number, 7);
  EXPECT_EQ(in.surfaces[0].vertices, (std::vector<int>{ 10, 20, 30 }));
  EXPECT_EQ(in.surfaces[0].name, "tri");
  EXPECT_EQ(in.surfaces[0].line, 11);
  EXPECT_EQ(in.vertices.at(20), sr::Vec3(3, 0, 0));
}

TEST(View3DInput, ObstructionsAndNames)
{
  // A plate inside the box, written with and without its surface data, and a triangle
  // written with three vertex numbers. Subsurface 7 lies in obstruction 9, numbered
  // later as View3D numbers obstructions; 8 is combined with 1.
  std::string text = Box;
  text = text.substr(0, text.find("End of data"));
  text += "V 9  0.5 0.25 0.5\nV 10 1.5 0.25 0.5\nV 11 1.5 0.75 0.5\nV 12 0.5 0.75 0.5\n"
          "V 13 1 0.5 0.5\n"
          "S 7  9 10 13  9 0 0.3 window  ! three vertices, no v4\n"
          "S 8  1  2  4  0 0 1 0.9 floor-part\n"
          "O 9  9 10 11 12\n"
          "O 10 12 11 10 9 0 0 0 plate_below\n"
          "E\n";
  const sr::View3DInput in = parsed(text);
  ASSERT_EQ(in.surfaces.size(), 10u);
  const sr::View3DSurface& window = in.surfaces[6];
  EXPECT_EQ(window.vertices, (std::vector<int>{ 9, 10, 13 }));
  EXPECT_EQ(window.base, 9);
  EXPECT_EQ(window.name, "window");
  EXPECT_EQ(in.surfaces[7].combine, 1);
  const sr::View3DSurface& bare = in.surfaces[8];
  EXPECT_TRUE(bare.obstruction);
  EXPECT_EQ(bare.vertices.size(), 4u);
  EXPECT_EQ(bare.name, "");
  EXPECT_EQ(bare.emissivity, 0.0);
  const sr::View3DSurface& named = in.surfaces[9];
  EXPECT_TRUE(named.obstruction);
  EXPECT_EQ(named.name, "plate_below");
  EXPECT_EQ(named.vertices, (std::vector<int>{ 12, 11, 10, 9 }));
  EXPECT_FALSE(in.surfaces[0].obstruction);
}

TEST(View3DInput, ReadsFromAStream)
{
  std::istringstream stream(Box);
  sr::View3DInput in;
  std::string error;
  ASSERT_TRUE(sr::readView3DInput(stream, in, error)) << error;
  EXPECT_EQ(in.surfaces.size(), 6u);
}

// Lines 1 to 6 of every bad case: a title and four vertices of the unit square (z = 0).
const char* const Square = "T bad\nC eps=1e-4\nV 1 0 0 0\nV 2 1 0 0\nV 3 1 1 0\nV 4 0 1 0\n";
const char* const First = "S 1 1 2 3 4 0 0 0.5 a\n"; // a good surface on line 7

struct BadCase
{
  std::string text; ///< after Square
  int line;
  std::string message;
};

const std::vector<BadCase>& badCases()
{
  static const std::vector<BadCase> cases = {
    { "Q 1 2 3\n", 7, "unknown line type 'Q'" },
    { "Vertex5 0 0 0\n", 7, "expected V n x y z" },
    { "# a shell comment\n", 7, "'#' is no View3D comment" },
    { "M 1 1 2 3 4 0 0 0.5 m\n", 7, "mask and null surfaces" },
    { "N 1 1 2 3 4 0 0 0.5 m\n", 7, "mask and null surfaces" },
    { "X 1 0 0 0\n", 7, "coordinate transformations (X lines) are not supported" },
    { "F 3a\n", 7, "BLAST surface format (F 3a) is not supported" },
    { "F 2\n", 7, "geometry format '2' is not View3D's 3-D format" },
    { "F\n", 7, "no format" },
    { "V 5 1 2\n", 7, "expected V n x y z (5 fields), found 4" },
    { "V 5 1 2 3 4\n", 7, "expected V n x y z (5 fields), found 6" },
    { "V 5 1 two 3\n", 7, "vertex 5: coordinate 'two' is no finite number" },
    { "V 5 1 nan 3\n", 7, "coordinate 'nan' is no finite number" },
    { "V 1.5 0 0 0\n", 7, "vertex number '1.5' is no positive integer" },
    { "V 0 0 0 0\n", 7, "vertex number '0' is no positive integer" },
    { "V 4 0 2 0\n", 7, "vertex 4 is defined twice" },
    { "S 1 1 2 3\n", 7, "expected S n v1 v2 v3 v4 base cmb emit name (10 fields" },
    { "S 1 1 2 3 4 0 0 0.5 a extra\n", 7, "found 11" },
    { "S 1 1 2 3 4 0 0 0.5\n", 7, "is a field missing?" },
    { "O 1 1 2\n", 7, "expected O n v1 v2 v3 v4 [base cmb emit name]" },
    { "S one 1 2 3 4 0 0 0.5 a\n", 7, "surface number 'one' is no positive integer" },
    { "S 1 1 2 x 4 0 0 0.5 a\n", 7, "surface 1: vertex number 'x' is no integer >= 0" },
    { "S 1 1 2 3 4 0 0 high a\n", 7, "surface 1: emissivity 'high' is no finite number" },
    { "S 1 1 2 3 4 0 0 0 a\n", 7, "emissivity 0 is outside (0, 1]" },
    { "S 1 1 2 3 4 0 0 1.5 a\n", 7, "emissivity 1.5 is outside (0, 1]" },
    { "S 1 1 2 3 4 0 0 -0.2 a\n", 7, "emissivity -0.2 is outside (0, 1]" },
    { "O 1 1 2 3 4 0 0 2 o\n", 7, "emissivity 2 is outside [0, 1]" },
    { "S 1 1 2 3 9 0 0 0.5 a\n", 7, "surface 1: vertex 9 is not defined" },
    { std::string(First) + "S 1 1 2 3 0 0 0 0.5 b\n", 8,
      "surface 1 is defined twice (first on line 7)" },
    { "S 1 1 2 0 0 0 0 0.5 a\n", 7, "surface 1: fewer than 3 vertices" },
    { "S 1 1 0 3 4 0 0 0.5 a\n", 7, "fewer than 3 vertices (vertex 2 is 0" },
    { "S 1 1 2 2 3 0 0 0.5 a\n", 7, "surface 1: names vertex 2 twice" },
    { "V 5 2 0 0\nS 1 1 2 5 0 0 0 0.5 a\n", 8, "surface 1 has zero area" },
    { "V 5 1 1 1\nS 1 1 2 5 4 0 0 0.5 a\n", 8, "surface 1 is not planar" },
    { "V 5 2 0 0\nV 6 0.5 0.5 0\nV 7 0 2 0\nS 1 1 5 6 7 0 0 0.5 dart\n", 10,
      "surface 1 is not convex" },
    { "S 1 1 2 3 4 1 0 0.5 a\n", 7, "base '1' is no other surface's number" },
    { "S 1 1 2 3 4 7 0 0.5 a\n", 7, "surface 1: base 7 names no surface" },
    { "S 1 1 2 3 4 2 0 0.5 a\nS 2 1 2 3 4 0 0 0.5 b\n", 7,
      "base 2 is defined after it" },
    { "S 1 1 2 3 4 0 2 0.5 a\n", 7, "cmb 2 names no surface defined before this one" },
    { std::string(First) + "S 2 1 2 3 4 0 1 0.5 b\nS 3 1 2 3 4 0 2 0.5 c\n", 9,
      "cmb 2 is itself combined with 1" },
    { std::string(First) + "O 2 1 2 3 4 1 0 0 o\n", 8, "an obstruction (O) takes no base" },
    { "C eps=small\n", 7, "control eps='small' is no positive number" },
    { "C eps=-1\n", 7, "control eps='-1' is no positive number" },
    { "C encl=yes\n", 7, "control encl='yes' is no integer" },
    { "C maxO=8.5\n", 7, "control maxO='8.5' is no integer" },
    { "C encl=1 list\n", 7, "control 'list' has no value" },
    { "End of data\n", 7, "line 7: no surface (S or O line)" },
  };
  return cases;
}

TEST(View3DInput, EveryBadInputNamesItsLine)
{
  for (const BadCase& c : badCases())
  {
    SCOPED_TRACE(c.text);
    sr::View3DInput in;
    std::string error;
    EXPECT_FALSE(sr::parseView3DInput(std::string(Square) + c.text, in, error));
    const std::string where = "line " + std::to_string(c.line) + ": ";
    EXPECT_EQ(error.rfind(where, 0), 0u) << error;
    EXPECT_NE(error.find(c.message), std::string::npos) << error;
  }
}

TEST(View3DInput, EmptyTextHasNoSurface)
{
  sr::View3DInput in;
  std::string error;
  EXPECT_FALSE(sr::parseView3DInput("", in, error));
  EXPECT_EQ(error, "the input is empty: no surface (S or O line)");
  EXPECT_FALSE(sr::parseView3DInput("! only a comment\n\n", in, error));
  EXPECT_EQ(error.rfind("line 2: no surface", 0), 0u) << error;
}

TEST(View3DInput, UnknownControlsAreKeptAsWritten)
{
  const sr::View3DInput in =
    parsed(std::string(Square) + "C prjD=1 future=abc\n" + First);
  const std::vector<std::pair<std::string, std::string>> control = { { "eps", "1e-4" },
    { "prjD", "1" }, { "future", "abc" } };
  EXPECT_EQ(in.control, control);
}

} // namespace
