// Transport: form factors with visibility between patches, each with an error estimate.
//
// One integral per unordered pair: one patch (the *integrated side*, IntegratedSide.h) is
// integrated point by point against the exact visible factor of the other, and the other
// direction follows by reciprocity, A_i F_ij = A_j F_ji, which therefore holds exactly.
// A pair takes these steps (pairFormFactor):
//   - the facing test (backFacing): pairs that do not face each other transfer nothing;
//   - its visibility (PairVisibility.h): the shaft, the candidate list, the proofs;
//   - closed by a blocker: 0; nothing in between under the exact cut: the double contour
//     integral; else the receiver quadrature (ReceiverQuadrature.h), adaptive, to the
//     pair's error budget, its points' factors exact (blockers cut out) or from shadow
//     rays (SampledFactor.h).
#pragma once

#include "base/RadiosityTypes.h"
#include "kernels/ContourIntegral.h"
#include "scene/Bvh.h"
#include "scene/ContactLines.h"
#include "scene/Scene.h"
#include "transport/IntegratedSide.h"
#include "transport/PairScratch.h"
#include "transport/PairVisibility.h"
#include "transport/PatchPair.h"
#include "transport/ReceiverQuadrature.h"
#include "transport/SampledFactor.h"
#include "transport/TransportOptions.h"

#include <atomic>
#include <functional>
#include <string>
#include <vector>

namespace sr
{

class Executor;

class Transport
{
public:
  Transport(const Scene& scene, const TransportOptions& options);
  /// Its pieces hold references to one another.
  Transport(const Transport&) = delete;
  Transport& operator=(const Transport&) = delete;

  /// Empty unless the transport cannot work (VisibilityMode::Embree without a scene).
  const std::string& error() const;

  /// row[j] = F(j -> emitter) and error[j] its error estimate, for every patch j (0 for
  /// j == emitter), each pair to pairTolerance(). Receivers run in parallel; each writes
  /// only its own entries, so the row is the same on any thread count. With `progress`,
  /// the calling thread asks it (at `fraction`) several times a second whether to go on,
  /// and cancels when told not. With `hidden`, every j where (*hidden)[j] == stamp is
  /// known not to see the emitter (HiddenClusterPairs.h): 0 without being visited.
  void formFactorsTo(int emitter, std::vector<float>& row, std::vector<float>& error,
    VisibilityStats& stats, const Executor& executor, const ProgressCallback& progress = {},
    double fraction = 0, const std::vector<unsigned>* hidden = nullptr, unsigned stamp = 0) const;

  /// F(receiver -> emitter) for one pair, with its error estimate, refined until the
  /// estimate is within `tolerance` of the factor (relative; the solvers pass
  /// pairTolerance()), plus, for a pair without an emitter, a floor of tolerance / 2n
  /// (n patches), so that a row's errors sum to within `tolerance`.
  PairFactor pairFormFactor(int emitter, int receiver, double tolerance, PairScratch& scratch,
    VisibilityStats& stats) const;

  /// An abort: every pair in flight stops at its next check (between quadrature elements,
  /// between triangle pairs of a contour integral) and returns a meaningless value, which
  /// the caller, seeing cancelled(), drops. Any thread may call it.
  void cancel() const { Cancelled.store(true, std::memory_order_relaxed); }
  bool cancelled() const { return Cancelled.load(std::memory_order_relaxed); }
  /// The calling thread's poll while a loop of pairs runs (parallelForPolling): asks
  /// `progress` at `fraction`, and cancels when it says stop.
  std::function<void()> abortPoll(const ProgressCallback& progress, double fraction) const;

  /// The patch of the pair whose area is integrated when nothing blocks (the smaller;
  /// the lower id on ties). A blocked pair may take the other (softerShadowsOnTarget).
  int integratedSide(int a, int b) const { return Side.byArea(a, b); }

  /// The depth limit maxSubdivision = 0 stands for: 4 where the reflectance passes 0.95
  /// (a stiff scene multiplies each row's error by up to 1 / (1 - rho)), else, for the
  /// exact cut (TransportOptions::exactCut), 2 where the pair tolerance is at least
  /// 1.75e-4 (the default target error 1e-3 with the reflectance up to 0.825) and 1 where
  /// it is at least 2e-2 (a target of 0.1 with the reflectance up to 0.8), else 3.
  /// Below the tolerance each depth was measured at, one level more for every fourfold
  /// tighter tolerance (levelsBeyond), so that a smaller TargetError is not stopped by the
  /// depth limit it was not measured for.
  static int automaticDepth(const Scene& scene, double targetError, bool exactCut = true);

  /// The depth limit in force: maxSubdivision, or automaticDepth when it is 0.
  static int depthLimit(const Scene& scene, const TransportOptions& options);

  /// Levels beyond a depth measured at pair tolerance `measured` that `tolerance` asks for.
  static int levelsBeyond(double tolerance, double measured);
  /// At most this many: the per-pair element budget (MaxElements = 4^8 elements) stops
  /// a deeper pair anyway.
  static constexpr int MaxAutomaticExtraLevels = 4;

  /// The relative error each pair's integral is refined to for `targetError`:
  /// targetError (1 - max reflectance), that factor kept in [0.01, 1].
  static double pairTolerance(const Scene& scene, double targetError);

  /// pairTolerance(scene, options.targetError): what the solvers refine each pair to.
  double pairTolerance() const { return PairTolerance; }

  /// True when neither patch faces the other (one lies wholly on or behind the other's
  /// plane): then no energy moves between them. The one facing test of the engine.
  static bool backFacing(const Scene& scene, int a, int b);

  /// Quadrature elements one pair may use (ReceiverQuadrature::MaxElements).
  static constexpr std::size_t MaxElements = ReceiverQuadrature::MaxElements;

private:
  friend class TransportProbe;

  /// A pair known to have nothing in between, under the exact cut: the double contour
  /// integral, F(receiver -> emitter).
  PairFactor contourPair(const PatchPair& pair, int receiver, VisibilityStats& stats) const;
  /// A pair integrated by the receiver quadrature, F(receiver -> emitter) by reciprocity.
  PairFactor quadraturePair(PatchPair& pair, int emitter, int receiver, PairScratch& scratch,
    VisibilityStats& stats) const;
  /// The pair's error budget for `tolerance` (pairFormFactor).
  PairErrorBudget errorBudget(const PatchPair& pair, double tolerance) const;
  /// The unoccluded pair's contour integral, refined as far as the pair's budget asks.
  ContourResult contourFactor(const PatchPair& pair) const;

  const Scene& TheScene;
  const TransportOptions Options;
  const double PairTolerance;
  Bvh Hierarchy;
  /// Per patch, where others stand on it (exact cut only; empty otherwise).
  std::vector<PatchContacts> Contacts;
  mutable std::atomic<bool> Cancelled{ false };
  IntegratedSide Side;
  PairVisibility Visibility;
  SampledFactor Sampled;
  ReceiverQuadrature Quadrature;
};

} // namespace sr
