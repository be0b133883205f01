/**
 * @class   vtkShaftRadiosityExecutor
 * @brief   sr::Executor backed by vtkSMPTools (private to ShaftRadiosity::Filters).
 *
 * The engine runs its parallel loops through sr::Executor and knows nothing of VTK.
 * This one hands them to vtkSMPTools::For, so the ParaView/VTK thread settings
 * (backend, VTK_SMP_MAX_THREADS) apply. It selects the STDThread backend: ParaView's
 * VTK defaults to Sequential. Not wrapped (it includes engine headers).
 */
#ifndef vtkShaftRadiosityExecutor_h
#define vtkShaftRadiosityExecutor_h

#include "Radiosity.h" // sr::Executor

class vtkShaftRadiosityExecutor : public sr::Executor
{
public:
  /// numberOfThreads: 0 = every core (vtkSMPTools' own default), 1 = sequential.
  explicit vtkShaftRadiosityExecutor(int numberOfThreads);

  void parallelFor(std::size_t n,
    const std::function<void(std::size_t, std::size_t)>& body) const override;
};

#endif
