// View3DInput: the input file of View3D (G. Walton, NIST, NISTIR 6925), the view-factor
// program thermal engineers already describe their rooms and enclosures for. Its 3-D
// layouts, one element per line, the line's first word saying which:
//
//   T  a title: the rest of the line (the last T line wins)
//   C  eps=1e-4 encl=1 maxU=8 ...   control values, name=value, any order
//   F  3 or 3a                      the geometry format (3 when there is no F line)
//   ! or /                          a comment, on its own line or after the data
//   E (End of data) or *            the end; nothing after it is read
//
// F 3, "vertex and surface" (usually a .vs3 file):
//
//   V  n  x y z                     vertex n
//   S  n  v1 v2 v3 v4  base cmb emit name   surface n (v4 = 0: a triangle)
//   O  n  v1 v2 v3 v4  [base cmb emit name] an obstruction: it blocks, takes no part
//
// A surface's vertices run counter-clockwise seen from its active (front) side. A
// triangle may also be written with three vertex numbers and no 0. base is the surface
// a subsurface lies in, cmb the surface it is combined with (0: none; both must be
// numbered before it); emit is the emissivity, in (0, 1]; name has no blanks.
//
// F 3a, BLAST's surfaces: no V lines; each surface line names a shape instead of its
// vertices, and the numbers on the lines after it place it:
//
//   S  n  shape  base cmb emit name      (O: base cmb emit name may be left out)
//      x0 y0 z0  azimuth tilt            the origin of the surface's plane, its facing
//      width height                      shape R: a rectangle, its lower left corner at
//                                        the origin seen from the front
//      u1 v1  u2 v2  u3 v3  [u4 v4]      shape Q (4 corners) or T (3): plane coordinates
//
// The azimuth is the compass direction the front faces, in degrees clockwise from +y
// (north); the tilt is the front's angle from straight up (0 faces up, 90 is a wall, 180
// faces down). The plane's u axis is horizontal, to the right seen from the front:
// (-cos az, sin az, 0); v completes the right-handed frame with the front normal
// (sin tilt sin az, sin tilt cos az, cos tilt), so that v points up a wall. A point
// (u, v) of the plane is origin + u U + v V. Corners are given counter-clockwise seen
// from the front; the numbers may be spread over any number of lines. Each surface's
// corners become vertices of their own, numbered on from 1 in the order given (no
// corner is shared).
//
// Refused, with the line: any other element (mask and null surfaces M and N, the
// coordinate transformation X), '#' (no View3D comment), a missing or extra field, a
// value that is no number, a vertex or surface number that is not a positive integer,
// one defined twice, a vertex not defined before the surface that uses it, a cmb that
// names no earlier surface or one itself combined, a base that names no surface or a
// later one that is no obstruction, an emissivity outside (0, 1], a surface with fewer
// than 3 vertices or a vertex twice, a zero-area, non-planar or non-convex surface, and
// a file without surfaces; in F 3a also a V line, a shape other than R, Q or T, a
// surface whose numbers are too few (the next element or the end comes first) or too
// many, corners that run clockwise seen from the front, and an F line that changes the
// format after vertices or surfaces.
#pragma once

#include "base/Vec3.h"

#include <iosfwd>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace sr
{

struct View3DSurface
{
  int number = 0;            ///< View3D's surface number
  std::vector<int> vertices; ///< 3 or 4 vertex numbers, in the file's order
  int base = 0;              ///< the surface this one lies in (0: none)
  int combine = 0;           ///< the surface this one is combined with (0: none)
  double emissivity = 0;     ///< in (0, 1]; for an obstruction as written (0 if not)
  std::string name;          ///< may be empty for an obstruction
  bool obstruction = false;  ///< an O line: blocks, takes no part in the exchange
  int line = 0;              ///< the line it was read from (F 3a: its surface line)
};

struct View3DInput
{
  std::string title;
  std::map<int, Vec3> vertices;        ///< vertex number -> point
  std::vector<View3DSurface> surfaces; ///< in the file's order
  double eps = 1e-4;                   ///< eps= (View3D's default when absent)
  int enclosure = 0;                   ///< encl= (0: not claimed to be closed)
  /// Every name=value of the C lines as written, in order (names as spelled).
  std::vector<std::pair<std::string, std::string>> control;
};

/// Reads View3D input text. False, with a message "line N: ..." naming the line, on
/// anything the header above lists as refused; `input` is then unspecified.
bool readView3DInput(std::istream& in, View3DInput& input, std::string& error);
bool parseView3DInput(const std::string& text, View3DInput& input, std::string& error);

} // namespace sr
