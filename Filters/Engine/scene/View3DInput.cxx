#include "scene/View3DInput.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <climits>
#include <cmath>
#include <cstdlib>
#include <istream>
#include <sstream>

namespace sr
{
namespace
{

/// The words of a line up to a comment: View3D's comments start with '!' or '/', on
/// their own line or after the data.
std::vector<std::string> dataWords(const std::string& raw)
{
  std::istringstream in(raw);
  std::vector<std::string> words;
  std::string w;
  while (in >> w && w[0] != '!' && w[0] != '/')
  {
    words.push_back(w);
  }
  return words;
}

std::string lower(std::string s)
{
  std::transform(s.begin(), s.end(), s.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

bool toInteger(const std::string& word, int& value)
{
  char* end = nullptr;
  errno = 0;
  const long v = std::strtol(word.c_str(), &end, 10);
  if (word.empty() || errno != 0 || end != word.c_str() + word.size() || v < INT_MIN ||
    v > INT_MAX)
  {
    return false;
  }
  value = static_cast<int>(v);
  return true;
}

bool toReal(const std::string& word, double& value)
{
  char* end = nullptr;
  const double v = std::strtod(word.c_str(), &end);
  if (word.empty() || end != word.c_str() + word.size() || !std::isfinite(v))
  {
    return false;
  }
  value = v;
  return true;
}

/// The control names View3D reads as integers (eps is the one real).
bool isIntegerControl(const std::string& name)
{
  static const char* const names[] = { "maxu", "maxo", "mino", "row", "col", "encl", "emit",
    "out", "list", "prjd", "maxv" };
  return std::find(std::begin(names), std::end(names), name) != std::end(names);
}

/// The polygon's largest distance between two corners: the scale of its tolerances.
double diameter(const std::vector<Vec3>& p)
{
  double d = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
  {
    for (std::size_t j = i + 1; j < p.size(); ++j)
    {
      d = std::max(d, length(p[j] - p[i]));
    }
  }
  return d;
}

/// Why the polygon is no surface View3D computes with (zero area, a quadrilateral out of
/// its plane or not convex); empty when it is one.
std::string shapeProblem(const std::vector<Vec3>& p)
{
  const double d = diameter(p);
  const Vec3 a = areaVector(p.data(), static_cast<int>(p.size()));
  if (!std::isfinite(d) || !std::isfinite(length(a)))
  {
    // Finite numbers can still place a corner past the largest double (an F 3a origin
    // and a width near it): nothing downstream can compute with infinities.
    return "has coordinates too large to compute with";
  }
  if (!(d > 0) || !(length(a) > 1e-12 * d * d))
  {
    return "has zero area";
  }
  const Vec3 n = normalize(a);
  for (std::size_t k = 0; k < p.size(); ++k)
  {
    if (std::fabs(dot(p[k] - p[0], n)) > 1e-5 * d)
    {
      return "is not planar (its vertices lie off one plane)";
    }
  }
  for (std::size_t k = 0; k < p.size(); ++k)
  {
    const Vec3& prev = p[(k + p.size() - 1) % p.size()];
    const Vec3& next = p[(k + 1) % p.size()];
    if (dot(cross(p[k] - prev, next - p[k]), n) <= 1e-9 * d * d)
    {
      return "is not convex (View3D takes convex quadrilaterals)";
    }
  }
  return {};
}

/// sin and cos of an angle in degrees, exact at the multiples of 90 (a wall's azimuth and
/// tilt), so that an axis-aligned F 3a surface has the same corners as its F 3 twin.
double sinDegrees(double degrees)
{
  double r = std::fmod(degrees, 360.0);
  r = r < 0 ? r + 360.0 : r;
  if (r == 0 || r == 180)
  {
    return 0;
  }
  if (r == 90 || r == 270)
  {
    return r == 90 ? 1 : -1;
  }
  return std::sin(r * 3.14159265358979323846 / 180);
}

double cosDegrees(double degrees)
{
  return sinDegrees(degrees + 90); // exact at the multiples of 90 as sinDegrees is
}

/// An F 3a shape letter (either case): R a rectangle, Q a quadrilateral, T a triangle.
char shapeLetter(const std::string& word)
{
  const char c = word.size() == 1 ? static_cast<char>(std::toupper(static_cast<unsigned char>(word[0]))) : 0;
  return c == 'R' || c == 'Q' || c == 'T' ? c : 0;
}

/// How many numbers place an F 3a surface of that shape, and what they are.
std::size_t shapeNumbers(char shape)
{
  return shape == 'R' ? 7 : shape == 'Q' ? 13 : 11;
}

std::string shapeLayout(char shape)
{
  const std::string frame = "x0 y0 z0 azimuth tilt";
  return shape == 'R' ? frame + " width height"
    : frame + (shape == 'Q' ? " and 4 corners u v" : " and 3 corners u v");
}

/// One pass over the text, line by line; each element's reader checks its own line.
class Reader
{
public:
  Reader(View3DInput& input, std::string& error) : input_(input), error_(error) {}

  bool line(const std::string& raw);
  bool finish();
  bool ended() const { return ended_; }

private:
  bool fail(const std::string& message)
  {
    error_ = "line " + std::to_string(line_) + ": " + message;
    return false;
  }
  bool element(char type, const std::string& raw, const std::vector<std::string>& words);
  bool title(const std::string& raw);
  bool control(const std::vector<std::string>& words);
  bool controlValue(const std::string& name, const std::string& value);
  bool format(const std::vector<std::string>& words);
  bool vertex(const std::vector<std::string>& words);
  bool surface(const std::vector<std::string>& words, bool obstruction);
  bool surfaceVertices(const std::vector<std::string>& words, int fields, View3DSurface& s);
  bool surfaceData(const std::vector<std::string>& words, std::size_t first, View3DSurface& s);
  bool combinedWith(const std::string& word, View3DSurface& s);
  bool bases();
  const View3DSurface* find(int number) const;
  bool surfaceShape(const View3DSurface& s);
  bool blastSurface(const std::vector<std::string>& words, bool obstruction);
  bool placementNumbers(const std::vector<std::string>& words);
  bool placeSurface();

  View3DInput& input_;
  std::string& error_;
  int line_ = 0;
  bool ended_ = false;
  bool blast_ = false;    ///< F 3a
  bool geometry_ = false; ///< a V, S or O line was read (the format is fixed from then on)
  /// F 3a: the surface whose placing numbers are still being read, its shape and them.
  bool placing_ = false;
  View3DSurface placed_;
  char shape_ = 0;
  std::vector<double> numbers_;
};

bool Reader::line(const std::string& raw)
{
  ++line_;
  const std::vector<std::string> words = dataWords(raw);
  if (words.empty())
  {
    return true; // blank, or a comment alone
  }
  if (placing_)
  {
    return placementNumbers(words);
  }
  // View3D reads an element's kind from the first character of the line's first word.
  const char type = static_cast<char>(std::toupper(static_cast<unsigned char>(words[0][0])));
  return element(type, raw, words);
}

bool Reader::element(char type, const std::string& raw, const std::vector<std::string>& words)
{
  switch (type)
  {
    case 'T': return title(raw);
    case 'C': return control(words);
    case 'F': return format(words);
    case 'V': return vertex(words);
    case 'S': return surface(words, false);
    case 'O': return surface(words, true);
    case 'E':
    case '*': ended_ = true; return true;
    case 'M':
    case 'N':
      return fail("mask and null surfaces (M, N lines) are not supported");
    case 'X':
      return fail("coordinate transformations (X lines) are not supported");
    case '#':
      return fail("'#' is no View3D comment: start comments with '!' or '/'");
    default:
      return fail("unknown line type '" + words[0] +
        "' (View3D's 3-D elements: T, C, F, V, S, O, E; comments start with '!' or '/')");
  }
}

bool Reader::title(const std::string& raw)
{
  // The rest of the line after the first word, comments and all, as View3D keeps it.
  std::istringstream in(raw);
  std::string first, rest;
  in >> first;
  std::getline(in, rest);
  const auto b = rest.find_first_not_of(" \t\r");
  const auto e = rest.find_last_not_of(" \t\r");
  input_.title = b == std::string::npos ? std::string() : rest.substr(b, e - b + 1);
  return true;
}

bool Reader::control(const std::vector<std::string>& words)
{
  // name=value, name = value or name value, separated by blanks or commas, as View3D
  // splits them (on '=', ',' and blanks).
  std::string joined;
  for (std::size_t i = 1; i < words.size(); ++i)
  {
    joined += words[i] + ' ';
  }
  std::replace(joined.begin(), joined.end(), '=', ' ');
  std::replace(joined.begin(), joined.end(), ',', ' ');
  std::istringstream in(joined);
  std::string name, value;
  while (in >> name)
  {
    if (!(in >> value))
    {
      return fail("control '" + name + "' has no value (write " + name + "=value)");
    }
    if (!controlValue(name, value))
    {
      return false;
    }
  }
  return true;
}

bool Reader::controlValue(const std::string& name, const std::string& value)
{
  const std::string key = lower(name);
  int integer = 0;
  double real = 0;
  if (key == "eps")
  {
    if (!toReal(value, real) || !(real > 0))
    {
      return fail("control eps='" + value + "' is no positive number");
    }
    input_.eps = real;
  }
  else if (isIntegerControl(key) && !toInteger(value, integer))
  {
    return fail("control " + name + "='" + value + "' is no integer");
  }
  if (key == "encl")
  {
    input_.enclosure = integer != 0 ? 1 : 0; // View3D takes any other value for 1
  }
  input_.control.emplace_back(name, value);
  return true;
}

bool Reader::format(const std::vector<std::string>& words)
{
  if (words.size() < 2)
  {
    return fail("the geometry line F has no format (F 3)");
  }
  if (words.size() > 2)
  {
    return fail("the geometry line F takes one value (F 3), found " +
      std::to_string(words.size() - 1));
  }
  const bool blast = lower(words[1]) == "3a";
  if (!blast && words[1] != "3")
  {
    return fail("geometry format '" + words[1] +
      "' is none of View3D's 3-D formats (F 3, or F 3a for BLAST's surfaces)");
  }
  if (geometry_ && blast != blast_)
  {
    return fail("F " + words[1] + " after vertices or surfaces of F " + (blast_ ? "3a" : "3") +
      ": the F line comes before them");
  }
  blast_ = blast;
  return true;
}

bool Reader::vertex(const std::vector<std::string>& words)
{
  if (blast_)
  {
    return fail("V lines belong to F 3: in F 3a each surface gives its corners on the lines after it");
  }
  geometry_ = true;
  if (words.size() != 5)
  {
    return fail("expected V n x y z (5 fields), found " + std::to_string(words.size()));
  }
  int n = 0;
  if (!toInteger(words[1], n) || n <= 0)
  {
    return fail("vertex number '" + words[1] + "' is no positive integer");
  }
  Vec3 p;
  for (int k = 0; k < 3; ++k)
  {
    if (!toReal(words[2 + k], p[k]))
    {
      return fail("vertex " + std::to_string(n) + ": coordinate '" + words[2 + k] +
        "' is no finite number");
    }
  }
  if (!input_.vertices.emplace(n, p).second)
  {
    return fail("vertex " + std::to_string(n) + " is defined twice");
  }
  return true;
}

bool Reader::surface(const std::vector<std::string>& words, bool obstruction)
{
  geometry_ = true;
  if (blast_)
  {
    return blastSurface(words, obstruction);
  }
  if (words.size() >= 3 && shapeLetter(words[2]))
  {
    return fail("surface " + words[1] + ": '" + words[2] +
      "' is a shape of the BLAST format (R, Q and T): write F 3a before the surfaces, "
      "or name the vertices (S n v1 v2 v3 v4 base cmb emit name)");
  }
  // S n v1 v2 v3 v4 base cmb emit name (v4 may be left out for a triangle); an O line
  // may stop after its vertices.
  const std::size_t count = words.size();
  const bool withData = !obstruction || count >= 9;
  const int fields = static_cast<int>(count) - 2 - (withData ? 4 : 0);
  if (fields != 3 && fields != 4)
  {
    return fail(std::string("expected ") +
      (obstruction ? "O n v1 v2 v3 v4 [base cmb emit name] (6 or 10 fields" :
                     "S n v1 v2 v3 v4 base cmb emit name (10 fields") +
      ", one fewer for a triangle written without v4), found " + std::to_string(count));
  }
  View3DSurface s;
  s.obstruction = obstruction;
  s.line = line_;
  if (!toInteger(words[1], s.number) || s.number <= 0)
  {
    return fail("surface number '" + words[1] + "' is no positive integer");
  }
  if (const View3DSurface* other = find(s.number))
  {
    return fail("surface " + words[1] + " is defined twice (first on line " +
      std::to_string(other->line) + ")");
  }
  if (!surfaceVertices(words, fields, s))
  {
    return false;
  }
  if (withData && !surfaceData(words, 2 + static_cast<std::size_t>(fields), s))
  {
    if (fields == 3)
    {
      error_ += " (a line of " + std::to_string(count) +
        " fields is read as a triangle without v4: is a field missing?)";
    }
    return false;
  }
  if (!surfaceShape(s))
  {
    return false;
  }
  input_.surfaces.push_back(s);
  return true;
}

bool Reader::surfaceVertices(const std::vector<std::string>& words, int fields, View3DSurface& s)
{
  const std::string what = "surface " + std::to_string(s.number) + ": ";
  for (int k = 0; k < fields; ++k)
  {
    int v = 0;
    if (!toInteger(words[2 + k], v) || v < 0)
    {
      return fail(what + "vertex number '" + words[2 + k] + "' is no integer >= 0");
    }
    if (v == 0 && k == 3)
    {
      break; // the fourth vertex 0: a triangle
    }
    if (v == 0)
    {
      return fail(what + "fewer than 3 vertices (vertex " + std::to_string(k + 1) +
        " is 0; only the fourth may be 0, for a triangle)");
    }
    if (input_.vertices.find(v) == input_.vertices.end())
    {
      return fail(what + "vertex " + std::to_string(v) + " is not defined (V " +
        std::to_string(v) + " x y z on an earlier line)");
    }
    if (std::find(s.vertices.begin(), s.vertices.end(), v) != s.vertices.end())
    {
      return fail(what + "names vertex " + std::to_string(v) + " twice");
    }
    s.vertices.push_back(v);
  }
  return true;
}

bool Reader::surfaceData(const std::vector<std::string>& words, std::size_t first, View3DSurface& s)
{
  const std::string what = "surface " + std::to_string(s.number) + ": ";
  if (!toInteger(words[first], s.base) || s.base < 0 || s.base == s.number)
  {
    return fail(what + "base '" + words[first] + "' is no other surface's number (0 for none)");
  }
  if (!combinedWith(words[first + 1], s))
  {
    return false;
  }
  if (s.obstruction && (s.base != 0 || s.combine != 0))
  {
    return fail(what + "an obstruction (O) takes no base or cmb surface (write 0 0)");
  }
  const std::string& e = words[first + 2];
  if (!toReal(e, s.emissivity))
  {
    return fail(what + "emissivity '" + e + "' is no finite number");
  }
  if (!s.obstruction && !(s.emissivity > 0 && s.emissivity <= 1))
  {
    return fail(what + "emissivity " + e + " is outside (0, 1]");
  }
  if (s.obstruction && !(s.emissivity >= 0 && s.emissivity <= 1))
  {
    return fail(what + "emissivity " + e + " is outside [0, 1]");
  }
  s.name = words[first + 3];
  return true;
}

bool Reader::combinedWith(const std::string& word, View3DSurface& s)
{
  const std::string what = "surface " + std::to_string(s.number) + ": cmb ";
  if (!toInteger(word, s.combine) || s.combine < 0)
  {
    return fail(what + "'" + word + "' is no surface number (0 for none)");
  }
  if (s.combine == 0)
  {
    return true;
  }
  const View3DSurface* other = find(s.combine);
  if (!other)
  {
    return fail(what + word + " names no surface defined before this one");
  }
  if (other->combine != 0)
  {
    return fail(what + word + " is itself combined with " + std::to_string(other->combine) +
      ": combine with that one (no chains)");
  }
  return true;
}

const View3DSurface* Reader::find(int number) const
{
  for (const View3DSurface& s : input_.surfaces)
  {
    if (s.number == number)
    {
      return &s;
    }
  }
  return nullptr;
}

bool Reader::blastSurface(const std::vector<std::string>& words, bool obstruction)
{
  // S n shape base cmb emit name; an O line may stop after its shape.
  const std::size_t count = words.size();
  if (count != 7 && !(obstruction && count == 3))
  {
    return fail(std::string("expected ") +
      (obstruction ? "O n shape [base cmb emit name] (3 or 7 fields" : "S n shape base cmb emit name (7 fields") +
      " in F 3a, the numbers that place it on the lines after it), found " + std::to_string(count));
  }
  View3DSurface s;
  s.obstruction = obstruction;
  s.line = line_;
  if (!toInteger(words[1], s.number) || s.number <= 0)
  {
    return fail("surface number '" + words[1] + "' is no positive integer");
  }
  if (const View3DSurface* other = find(s.number))
  {
    return fail("surface " + words[1] + " is defined twice (first on line " +
      std::to_string(other->line) + ")");
  }
  shape_ = shapeLetter(words[2]);
  if (!shape_)
  {
    return fail("surface " + words[1] + ": shape '" + words[2] +
      "' is none of F 3a's R (rectangle), Q (quadrilateral) and T (triangle)");
  }
  if (count == 7 && !surfaceData(words, 3, s))
  {
    return false;
  }
  placed_ = s;
  placing_ = true;
  numbers_.clear();
  return true;
}

bool Reader::placementNumbers(const std::vector<std::string>& words)
{
  const std::size_t needed = shapeNumbers(shape_);
  const std::string what = "surface " + std::to_string(placed_.number) + " (line " +
    std::to_string(placed_.line) + ", shape " + shape_ + "): ";
  for (const std::string& word : words)
  {
    double v = 0;
    if (!toReal(word, v))
    {
      return fail(what + "'" + word + "' is no number, after " + std::to_string(numbers_.size()) +
        " of the " + std::to_string(needed) + " that place it (" + shapeLayout(shape_) + ")");
    }
    if (numbers_.size() == needed)
    {
      return fail(what + "more numbers than the " + std::to_string(needed) + " that place it (" +
        shapeLayout(shape_) + ")");
    }
    numbers_.push_back(v);
  }
  return numbers_.size() < needed || placeSurface();
}

bool Reader::placeSurface()
{
  placing_ = false;
  View3DSurface& s = placed_;
  const std::string what = "surface " + std::to_string(s.number) + ": ";
  const double* n = numbers_.data();
  const Vec3 origin(n[0], n[1], n[2]);
  const double sa = sinDegrees(n[3]), ca = cosDegrees(n[3]);
  const double st = sinDegrees(n[4]), ct = cosDegrees(n[4]);
  const Vec3 u(-ca, sa, 0), v(-ct * sa, -ct * ca, st);
  std::vector<std::pair<double, double>> corners;
  if (shape_ == 'R')
  {
    if (!(n[5] > 0 && n[6] > 0))
    {
      return fail(what + "a rectangle's width and height must be positive, found " +
        std::to_string(n[5]) + " x " + std::to_string(n[6]));
    }
    corners = { { 0, 0 }, { n[5], 0 }, { n[5], n[6] }, { 0, n[6] } };
  }
  else
  {
    for (std::size_t k = 5; k + 1 < numbers_.size(); k += 2)
    {
      corners.emplace_back(n[k], n[k + 1]);
    }
  }
  // Counter-clockwise in (u, v) is counter-clockwise seen from the front the azimuth and
  // tilt give: a clockwise list would make the other side active.
  double twiceArea = 0, extent = 0;
  for (std::size_t k = 0; k < corners.size(); ++k)
  {
    const auto& a = corners[k];
    const auto& b = corners[(k + 1) % corners.size()];
    twiceArea += a.first * b.second - b.first * a.second;
    extent = std::max({ extent, std::fabs(a.first - b.first), std::fabs(a.second - b.second) });
  }
  if (twiceArea < -1e-12 * extent * extent)
  {
    return fail(what + "its corners run clockwise seen from the front its azimuth and tilt "
                       "give: list them counter-clockwise");
  }
  for (const auto& c : corners)
  {
    const int number = input_.vertices.empty() ? 1 : input_.vertices.rbegin()->first + 1;
    input_.vertices.emplace(number, origin + c.first * u + c.second * v);
    s.vertices.push_back(number);
  }
  if (!surfaceShape(s))
  {
    return false;
  }
  input_.surfaces.push_back(s);
  return true;
}

bool Reader::surfaceShape(const View3DSurface& s)
{
  std::vector<Vec3> p;
  for (const int v : s.vertices)
  {
    p.push_back(input_.vertices.at(v));
  }
  const std::string problem = shapeProblem(p);
  return problem.empty() || fail("surface " + std::to_string(s.number) + " " + problem);
}

/// A subsurface's base comes before it, or is an obstruction (View3D numbers those after
/// every radiating surface, and lets them hold radiating subsurfaces).
bool Reader::bases()
{
  for (const View3DSurface& s : input_.surfaces)
  {
    const View3DSurface* base = s.base != 0 ? find(s.base) : &s;
    if (!base || (!base->obstruction && base > &s))
    {
      line_ = s.line;
      return fail("surface " + std::to_string(s.number) + ": base " + std::to_string(s.base) +
        (base ? " is defined after it (a base comes first, unless it is an obstruction)"
              : " names no surface"));
    }
  }
  return true;
}

bool Reader::finish()
{
  if (line_ == 0)
  {
    error_ = "the input is empty: no surface (S or O line)";
    return false;
  }
  if (placing_)
  {
    return fail("surface " + std::to_string(placed_.number) + " (line " +
      std::to_string(placed_.line) + ", shape " + shape_ + "): the input ends after " +
      std::to_string(numbers_.size()) + " of the " + std::to_string(shapeNumbers(shape_)) +
      " numbers that place it (" + shapeLayout(shape_) + ")");
  }
  if (input_.surfaces.empty())
  {
    return fail("no surface (S or O line) before the end of the input");
  }
  return bases();
}

} // namespace

bool readView3DInput(std::istream& in, View3DInput& input, std::string& error)
{
  input = View3DInput();
  Reader reader(input, error);
  std::string raw;
  while (!reader.ended() && std::getline(in, raw))
  {
    if (!reader.line(raw))
    {
      return false;
    }
  }
  if (in.bad())
  {
    error = "the input could not be read to its end (a read error)";
    return false;
  }
  return reader.finish();
}

bool parseView3DInput(const std::string& text, View3DInput& input, std::string& error)
{
  std::istringstream in(text);
  return readView3DInput(in, input, error);
}

} // namespace sr
