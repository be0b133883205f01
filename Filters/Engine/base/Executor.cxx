#include "base/Executor.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <thread>
#include <vector>

namespace sr
{

std::size_t Executor::threadCount() const
{
  return threads > 0 ? static_cast<std::size_t>(threads) : std::max(1u, std::thread::hardware_concurrency());
}

void Executor::parallelFor(
  std::size_t n, const std::function<void(std::size_t, std::size_t)>& body) const
{
  const std::size_t count = threadCount();
  // Many chunks per thread, taken as threads come free: items differ in cost by orders of
  // magnitude (a link between two clusters against one between two patches), and with a
  // few fixed shares one thread ends a costly share while the other waits.
  const std::size_t chunks = std::min(n, count * 32);
  if (count <= 1 || chunks <= 1)
  {
    if (n > 0)
    {
      body(0, n);
    }
    return;
  }
  std::vector<std::thread> pool;
  std::atomic_size_t next{ 0 };
  auto worker = [&]() {
    for (std::size_t c = next++; c < chunks; c = next++)
    {
      body(c * n / chunks, (c + 1) * n / chunks);
    }
  };
  for (std::size_t t = 0; t < std::min(count, chunks); ++t)
  {
    pool.emplace_back(worker);
  }
  for (std::thread& t : pool)
  {
    t.join();
  }
}

void parallelForPolling(const Executor& executor, std::size_t n,
  const std::function<void(std::size_t, std::size_t)>& body, const std::function<void()>& poll,
  double interval)
{
  if (!poll)
  {
    executor.parallelFor(n, body);
    return;
  }
  std::mutex m;
  std::condition_variable finished;
  bool done = false;
  std::thread loop([&] {
    executor.parallelFor(n, body);
    std::lock_guard<std::mutex> lock(m);
    done = true;
    finished.notify_one();
  });
  const auto wait = std::chrono::duration<double>(interval);
  std::unique_lock<std::mutex> lock(m);
  while (!finished.wait_for(lock, wait, [&] { return done; }))
  {
    lock.unlock();
    poll();
    lock.lock();
  }
  lock.unlock();
  loop.join();
}

} // namespace sr
