// View3D input files (View3DInput.h): a small enclosure read right, comments, blank
// lines and the end marker, obstructions, names, the BLAST format (F 3a) against the
// same surfaces written as F 3, and every bad input refused with the number of its line.
#include "scene/View3DInput.h"

#include <gtest/gtest.h>

#include <cmath>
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
  std::string text; ///< after the file's start (Square, or BlastStart for F 3a)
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
    { "F 3a\n", 7, "F 3a after vertices or surfaces of F 3: the F line comes before them" },
    { "F 2\n", 7, "geometry format '2' is none of View3D's 3-D formats" },
    { "S 1 R 0 0 0.5 a\n", 7, "surface 1: 'R' is a shape of the BLAST format (R, Q and T): write F 3a" },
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

// Each case's text after `start` is refused, the message starting with its line and
// holding its words.
void expectEachRefusedOnItsLine(const char* start, const std::vector<BadCase>& cases)
{
  for (const BadCase& c : cases)
  {
    SCOPED_TRACE(c.text);
    sr::View3DInput in;
    std::string error;
    EXPECT_FALSE(sr::parseView3DInput(std::string(start) + c.text, in, error));
    const std::string where = "line " + std::to_string(c.line) + ": ";
    EXPECT_EQ(error.rfind(where, 0), 0u) << error;
    EXPECT_NE(error.find(c.message), std::string::npos) << error;
  }
}

TEST(View3DInput, EveryBadInputNamesItsLine)
{
  expectEachRefusedOnItsLine(Square, badCases());
}

// The box of the other tests, 2 x 1 x 1, written twice: as F 3 and as F 3a (BLAST's
// shapes, placed by origin, azimuth and tilt), with its floor in two combined halves, its
// east wall in two triangles and a bare obstruction. Every facing of a box wall comes
// up: azimuths 0, 90, 180 and 270, tilts 0, 90 and 180.
const char* const TwinVertexFormat = R"(T  box, vertex format
C  encl=1
F  3
V  1   0   0   0
V  2   2   0   0
V  3   2   1   0
V  4   0   1   0
V  5   0   0   1
V  6   2   0   1
V  7   2   1   1
V  8   0   1   1
V  9   1   0   0
V 10   1   1   0
V 11   1.5 0.25 0.5
V 12   0.5 0.25 0.5
V 13   0.5 0.75 0.5
V 14   1.5 0.75 0.5
S  1   1  9 10  4   0  0  0.9  floor
S  2   5  8  7  6   0  0  0.8  ceiling
S  3   1  5  6  2   0  0  0.7  south
S  4   4  3  7  8   0  0  0.6  north
S  5   1  4  8  5   0  0  0.5  west
S  6   2  6  7  0   0  0  0.4  east-a
S  7   2  7  3  0   0  6  0.4  east-b
S  8   9  2  3 10   0  1  0.9  floor-b
O  9  11 12 13 14
End of data
)";

const char* const TwinBlastFormat = R"(T  box, BLAST format
C  encl=1
F  3a
!  n shape base cmb emit name
S  1  R  0 0 0.9 floor         ! faces up: tilt 0, u = +x for azimuth 180
   0 0 0   180 0   1 1
S  2  Q  0 0 0.8 ceiling       ! faces down: tilt 180, u = -x for azimuth 0
   2 0 1   0 180
   2 0   2 1   0 1   0 0
S  3  r  0 0 0.7 south         ! faces north (+y): its lower left corner is x = 2
   2 0 0   0 90   2 1
S  4  R  0 0 0.6 north         ! faces south
   0 1 0   180 90   2 1
S  5  R  0 0 0.5 west          ! faces east
   0 0 0   90 90   1 1
S  6  T  0 0 0.4 east-a        ! faces west; u = -y from y = 1
   2 1 0   270 90   1 0   1 1   0 1
S  7  t  0 6 0.4 east-b
   2 1 0
   270 90
   1 0   0 1
   0 0
S  8  R  0 1 0.9 floor-b
   1 0 0   180 0   1 1
O  9  R
   1.5 0.25 0.5   0 180   1 0.5
End of data
)";

/// The surface's corners, as points, from the first one.
std::vector<sr::Vec3> corners(const sr::View3DInput& in, const sr::View3DSurface& s)
{
  std::vector<sr::Vec3> p;
  for (const int v : s.vertices)
  {
    p.push_back(in.vertices.at(v));
  }
  return p;
}

/// `b` is `a` started at another corner, the same way round.
bool samePolygon(const std::vector<sr::Vec3>& a, const std::vector<sr::Vec3>& b)
{
  for (std::size_t start = 0; start < b.size() && a.size() == b.size(); ++start)
  {
    bool same = true;
    for (std::size_t k = 0; k < a.size() && same; ++k)
    {
      same = a[k] == b[(start + k) % b.size()];
    }
    if (same)
    {
      return true;
    }
  }
  return false;
}

TEST(View3DInput, BlastFormatGivesTheSamePolygonsAsVertexFormat)
{
  const sr::View3DInput vertex = parsed(TwinVertexFormat);
  const sr::View3DInput blast = parsed(TwinBlastFormat);
  ASSERT_EQ(blast.surfaces.size(), vertex.surfaces.size());
  EXPECT_EQ(blast.enclosure, 1);
  EXPECT_EQ(blast.title, "box, BLAST format");
  for (std::size_t k = 0; k < vertex.surfaces.size(); ++k)
  {
    const sr::View3DSurface& a = vertex.surfaces[k];
    const sr::View3DSurface& b = blast.surfaces[k];
    SCOPED_TRACE(a.name.empty() ? "obstruction" : a.name);
    EXPECT_EQ(b.number, a.number);
    EXPECT_EQ(b.name, a.name);
    EXPECT_EQ(b.base, a.base);
    EXPECT_EQ(b.combine, a.combine);
    EXPECT_EQ(b.emissivity, a.emissivity);
    EXPECT_EQ(b.obstruction, a.obstruction);
    // The same corners to the bit (the azimuths and tilts are multiples of 90 degrees),
    // the same way round: the same active side.
    EXPECT_TRUE(samePolygon(corners(vertex, a), corners(blast, b)));
  }
  // Each F 3a surface's corners are vertices of their own, numbered on from 1.
  EXPECT_EQ(blast.vertices.size(), 34u);
  EXPECT_EQ(blast.surfaces[0].vertices, (std::vector<int>{ 1, 2, 3, 4 }));
  EXPECT_EQ(blast.surfaces[5].vertices, (std::vector<int>{ 21, 22, 23 }));
  EXPECT_EQ(blast.surfaces[6].line, 18);
  // A rectangle's first corner is the origin, its lower left corner seen from the front.
  EXPECT_EQ(corners(blast, blast.surfaces[2])[0], sr::Vec3(2, 0, 0));
}

TEST(View3DInput, BlastFormatPlacesATiltedRectangle)
{
  // Facing azimuth 30 (east of north), 60 degrees from straight up.
  const sr::View3DInput in =
    parsed("F 3a\nS 4 R 0 0 0.5 roof\n1 2 3  30 60  2 0.5\n");
  ASSERT_EQ(in.surfaces.size(), 1u);
  const std::vector<sr::Vec3> p = corners(in, in.surfaces[0]);
  ASSERT_EQ(p.size(), 4u);
  const double d = 3.14159265358979323846 / 180;
  const sr::Vec3 front(std::sin(60 * d) * std::sin(30 * d), std::sin(60 * d) * std::cos(30 * d),
    std::cos(60 * d));
  const sr::Vec3 u(-std::cos(30 * d), std::sin(30 * d), 0); // horizontal, right seen from the front
  const sr::Vec3 v = cross(front, u);                          // up the slope
  const sr::Vec3 want[4] = { { 1, 2, 3 }, sr::Vec3(1, 2, 3) + 2 * u, sr::Vec3(1, 2, 3) + 2 * u + 0.5 * v,
    sr::Vec3(1, 2, 3) + 0.5 * v };
  for (int k = 0; k < 4; ++k)
  {
    EXPECT_LT(length(p[k] - want[k]), 1e-14) << k;
  }
  EXPECT_GT(v.z, 0);
  // Counter-clockwise seen from the front: the right-hand normal is the front.
  const sr::Vec3 n = normalize(areaVector(p.data(), 4));
  EXPECT_LT(length(n - front), 1e-14);
  EXPECT_NEAR(length(areaVector(p.data(), 4)), 2 * 2 * 0.5, 1e-14); // twice the area
}

// Lines 1 and 2 of every bad F 3a case.
const char* const BlastStart = "T bad\nF 3a\n";

TEST(View3DInput, EveryBadBlastInputNamesItsLine)
{
  const std::vector<BadCase> cases = {
    { "V 1 0 0 0\n", 3, "V lines belong to F 3: in F 3a each surface gives its corners" },
    { "S 1 X 0 0 0.5 a\n", 3, "surface 1: shape 'X' is none of F 3a's R (rectangle), Q" },
    { "S 1 RR 0 0 0.5 a\n", 3, "shape 'RR' is none of" },
    { "S 1 1 2 3 4 0 0 0.5 a\n", 3, "expected S n shape base cmb emit name (7 fields" },
    { "S 1 R 0 0 0.5\n", 3, "found 6" },
    { "O 1 R 0 0\n", 3, "expected O n shape [base cmb emit name] (3 or 7 fields" },
    { "S x R 0 0 0.5 a\n", 3, "surface number 'x' is no positive integer" },
    { "S 1 R 0 0 1.5 a\n", 3, "surface 1: emissivity 1.5 is outside (0, 1]" },
    { "S 1 R 0 2 0.5 a\n", 3, "cmb 2 names no surface defined before this one" },
    { "S 1 R 0 0 0.5 a\n0 0 0 0 90\nS 2 R 0 0 0.5 b\n", 5,
      "surface 1 (line 3, shape R): 'S' is no number, after 5 of the 7 that place it "
      "(x0 y0 z0 azimuth tilt width height)" },
    { "S 1 R 0 0 0.5 a\n0 0 0 0 90 1 1 1\n", 4, "more numbers than the 7 that place it" },
    { "S 1 R 0 0 0.5 a\n0 0 0 0 north 1 1\n", 4, "'north' is no number, after 4 of the 7" },
    { "S 1 Q 0 0 0.5 a\n0 0 0 0 90\n0 0 1 0 1 1\n", 5,
      "surface 1 (line 3, shape Q): the input ends after 11 of the 13 numbers that place it "
      "(x0 y0 z0 azimuth tilt and 4 corners u v)" },
    { "S 1 T 0 0 0.5 a\n0 0 0 0 90 0 0 1 0\nEnd of data\n", 5, "'End' is no number, after 9 of the 11" },
    { "S 1 R 0 0 0.5 a\n0 0 0 0 90 0 1\n", 4, "a rectangle's width and height must be positive" },
    { "S 1 R 0 0 0.5 a\n0 0 0 0 90 1 -1\n", 4, "width and height must be positive" },
    { "S 1 Q 0 0 0.5 a\n0 0 0 0 90\n0 0 0 1 1 1 1 0\n", 5, "surface 1: its corners run clockwise" },
    { "S 1 Q 0 0 0.5 a\n0 0 0 0 90\n0 0 2 0 0.5 0.5 0 2\n", 5, "surface 1 is not convex" },
    { "S 1 T 0 0 0.5 a\n0 0 0 0 90\n0 0 1 0 2 0\n", 5, "surface 1 has zero area" },
    { "S 1 R 0 0 0.9 a\n1.5e308 0 0 180 90 1e308 1\n", 4, "surface 1 has coordinates too large" },
    { "S 1 R 0 0 0.5 a\n0 0 0 0 90 1 1\nS 1 R 0 0 0.5 b\n", 5,
      "surface 1 is defined twice (first on line 3)" },
    { "S 1 R 0 0 0.5 a\n0 0 0 0 90 1 1\nF 3\n", 5, "F 3 after vertices or surfaces of F 3a" },
    { "S 1 R 0 0 0.5 a\n0 0 0 0 90 1 1\nM 2 R 1 0 0.5 m\n", 5, "mask and null surfaces" },
  };
  expectEachRefusedOnItsLine(BlastStart, cases);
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
