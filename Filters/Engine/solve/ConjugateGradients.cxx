#include "solve/ConjugateGradients.h"

namespace sr
{

int conjugateGradients(const SymmetricSystem& sys, const std::vector<double>& b,
  std::vector<double>& x, int limit, const std::function<bool(int, const std::vector<double>&)>& done,
  bool* brokeDown)
{
  const std::size_t n = sys.m.n;
  std::vector<double> r(n), z(n), p(n), q(n);
  sys.apply(x, q);
  for (std::size_t i = 0; i < n; ++i)
  {
    r[i] = sys.unknown[i] ? b[i] - q[i] : 0;
    z[i] = sys.unknown[i] ? r[i] / sys.diagonal[i] : 0;
  }
  p = z;
  double rz = 0;
  for (std::size_t i = 0; i < n; ++i)
  {
    rz += r[i] * z[i];
  }
  int it = 0;
  while (it < limit && !done(it, r))
  {
    sys.apply(p, q);
    double pq = 0;
    for (std::size_t i = 0; i < n; ++i)
    {
      pq += p[i] * q[i];
    }
    if (!(pq > 0))
    {
      if (brokeDown)
      {
        *brokeDown = true;
      }
      break;
    }
    const double alpha = rz / pq;
    double rzNext = 0;
    for (std::size_t i = 0; i < n; ++i)
    {
      x[i] += alpha * p[i];
      r[i] -= alpha * q[i];
      z[i] = sys.unknown[i] ? r[i] / sys.diagonal[i] : 0;
      rzNext += r[i] * z[i];
    }
    const double beta = rzNext / rz;
    rz = rzNext;
    for (std::size_t i = 0; i < n; ++i)
    {
      p[i] = z[i] + beta * p[i];
    }
    ++it;
  }
  return it;
}

} // namespace sr
