#include "vtkShaftRadiosityExecutor.h"

#include "vtkSMPTools.h"

#include <algorithm>
#include <cstdlib>
#include <cstring>

vtkShaftRadiosityExecutor::vtkShaftRadiosityExecutor(int numberOfThreads)
{
  // ParaView's VTK defaults to the Sequential backend; STDThread is compiled in.
  // Respect an explicit choice made through the environment.
  if (!std::getenv("VTK_SMP_BACKEND_IN_USE") &&
    std::strcmp(vtkSMPTools::GetBackend(), "STDThread") != 0)
  {
    vtkSMPTools::SetBackend("STDThread");
  }
  vtkSMPTools::Initialize(std::max(0, numberOfThreads));
  this->threads = vtkSMPTools::GetEstimatedNumberOfThreads();
}

void vtkShaftRadiosityExecutor::parallelFor(
  std::size_t n, const std::function<void(std::size_t, std::size_t)>& body) const
{
  if (n == 0)
  {
    return;
  }
  if (this->threads <= 1 || n == 1)
  {
    body(0, n);
    return;
  }
  // A grain of 1 makes STDThread far slower than sequential on light loops; many chunks
  // per thread still balance items whose costs differ by orders of magnitude.
  const vtkIdType grain =
    std::max<vtkIdType>(1, static_cast<vtkIdType>(n) / (32 * this->threads));
  vtkSMPTools::For(0, static_cast<vtkIdType>(n), grain,
    [&body](vtkIdType begin, vtkIdType end)
    { body(static_cast<std::size_t>(begin), static_cast<std::size_t>(end)); });
}
