#include "solve/Distribution.h"

namespace sr
{

std::vector<double> packStats(const VisibilityStats& v)
{
  std::vector<double> p;
  for (std::int64_t VisibilityStats::*c : VisibilityStats::Counters)
  {
    p.push_back(double(v.*c));
  }
  for (double VisibilityStats::*c : VisibilityStats::Sums)
  {
    p.push_back(v.*c);
  }
  return p;
}

VisibilityStats unpackStats(const std::vector<double>& p)
{
  VisibilityStats v;
  std::size_t k = 0;
  for (std::int64_t VisibilityStats::*c : VisibilityStats::Counters)
  {
    v.*c = static_cast<std::int64_t>(p[k++]);
  }
  for (double VisibilityStats::*c : VisibilityStats::Sums)
  {
    v.*c = p[k++];
  }
  return v;
}

} // namespace sr
