// Vec3: the double-precision 3-vector every engine part speaks.
// Double precision throughout: scenes range from millimetres to kilometres and the
// shaft and ray tests must stay exact enough that all visibility modes agree.
#pragma once

#include <cmath>

namespace sr
{

struct Vec3
{
  double x = 0, y = 0, z = 0;

  constexpr Vec3() = default;
  constexpr Vec3(double ax, double ay, double az) : x(ax), y(ay), z(az) {}

  constexpr double operator[](int i) const { return i == 0 ? x : (i == 1 ? y : z); }
  double& operator[](int i) { return i == 0 ? x : (i == 1 ? y : z); }

  constexpr Vec3 operator+(const Vec3& o) const { return { x + o.x, y + o.y, z + o.z }; }
  constexpr Vec3 operator-(const Vec3& o) const { return { x - o.x, y - o.y, z - o.z }; }
  constexpr Vec3 operator-() const { return { -x, -y, -z }; }
  constexpr Vec3 operator*(double s) const { return { x * s, y * s, z * s }; }
  constexpr Vec3 operator/(double s) const { return { x / s, y / s, z / s }; }
  Vec3& operator+=(const Vec3& o) { x += o.x; y += o.y; z += o.z; return *this; }
  Vec3& operator-=(const Vec3& o) { x -= o.x; y -= o.y; z -= o.z; return *this; }
  Vec3& operator*=(double s) { x *= s; y *= s; z *= s; return *this; }
  constexpr bool operator==(const Vec3& o) const { return x == o.x && y == o.y && z == o.z; }
  constexpr bool operator!=(const Vec3& o) const { return !(*this == o); }
};

inline constexpr Vec3 operator*(double s, const Vec3& v) { return v * s; }
inline constexpr double dot(const Vec3& a, const Vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline constexpr Vec3 cross(const Vec3& a, const Vec3& b)
{
  return { a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x };
}
inline double length(const Vec3& a) { return std::sqrt(dot(a, a)); }
inline Vec3 normalize(const Vec3& a)
{
  const double l = length(a);
  return l > 0 ? a / l : Vec3{};
}
// Plain comparisons, not std::fmin / fmax: those are library calls at -O2 without
// -ffast-math, and box growing (BVH builds, candidate hierarchies) spent a sixth of a
// large scene's time in them. Scene coordinates are checked finite, so the NaN rules of
// fmin do not matter here.
// A planar polygon's area vector (twice its area along its normal, by the corners'
// winding), summed over the whole fan from its first corner: unlike the cross product
// of two edges, it stays right where some corners are nearly collinear (a clip's output).
inline Vec3 areaVector(const Vec3* polygon, int count)
{
  Vec3 sum;
  for (int k = 1; k + 1 < count; ++k)
  {
    sum += cross(polygon[k] - polygon[0], polygon[k + 1] - polygon[0]);
  }
  return sum;
}

inline Vec3 vmin(const Vec3& a, const Vec3& b)
{
  return { b.x < a.x ? b.x : a.x, b.y < a.y ? b.y : a.y, b.z < a.z ? b.z : a.z };
}
inline Vec3 vmax(const Vec3& a, const Vec3& b)
{
  return { b.x > a.x ? b.x : a.x, b.y > a.y ? b.y : a.y, b.z > a.z ? b.z : a.z };
}
inline bool isFinite(const Vec3& a)
{
  return std::isfinite(a.x) && std::isfinite(a.y) && std::isfinite(a.z);
}

} // namespace sr
