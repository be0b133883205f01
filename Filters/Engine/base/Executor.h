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
  /// The threads a loop runs on: `threads`, or the hardware's count where it is 0.
  std::size_t threadCount() const;
};

/// executor.parallelFor(n, body), while the calling thread calls `poll` about every
/// `interval` seconds until the loop is done (the loop runs on a thread of its own
/// meanwhile). A solve's progress callback, where ParaView sees an abort, must run on
/// the thread that called the solve, and one pair can take minutes (a polygon of
/// thousands of vertices): this is how it still runs several times a second.
void parallelForPolling(const Executor& executor, std::size_t n,
  const std::function<void(std::size_t, std::size_t)>& body, const std::function<void()>& poll,
  double interval = 0.25);

} // namespace sr
