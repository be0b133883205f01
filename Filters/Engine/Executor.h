// Executor: how the engine runs loops in parallel without knowing about VTK. The VTK
// filters hand in one backed by vtkSMPTools; the default runs on std::thread. Work is
// split by index and every index writes only its own results, so answers do not depend
// on the thread count.
#pragma once

#include <cstddef>
#include <functional>

namespace sr
{

class Executor
{
public:
  virtual ~Executor() = default;
  /// Calls body(begin, end) over disjoint ranges covering [0, n), possibly concurrently.
  virtual void parallelFor(
    std::size_t n, const std::function<void(std::size_t, std::size_t)>& body) const;
  /// Threads used (1 = sequential); 0 picks std::thread::hardware_concurrency().
  int threads = 0;
};

} // namespace sr
