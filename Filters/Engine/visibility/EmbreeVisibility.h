// EmbreeVisibility: shadow rays answered by Intel Embree 3 (VisibilityMode::Embree), as a
// user with an Embree script would answer them: float32 triangles, a robust high-quality
// BVH, packets of 4 to 16 rays (one receiver point's), and a geometry filter that rejects the two reference patches'
// triangles (the engine's own modes never test them). It puts the comparison with the
// fastest CPU ray caster inside the product, on the solver's own rays.
//
// Built only where Embree 3 is found (Debian: libembree-dev); elsewhere available() is
// false and the solver refuses the mode with a message. Float32 vertices and rays are
// not the engine's doubles: near contacts Embree may disagree with the exact modes
// (TestVisibilityModes counts how often).
#pragma once

#include <memory>
#include <string>

namespace sr
{

class Scene;
struct ShadowSegment;

class EmbreeVisibility
{
public:
  /// True when this build has Embree.
  static bool available();

  /// Builds Embree's scene from the scene's triangles (no-op without Embree). `threads`
  /// is what Embree may use to build it (0 = all cores).
  EmbreeVisibility(const Scene& scene, int threads);
  ~EmbreeVisibility();
  EmbreeVisibility(const EmbreeVisibility&) = delete;
  EmbreeVisibility& operator=(const EmbreeVisibility&) = delete;

  /// Empty when the scene was built; otherwise why not.
  const std::string& error() const { return Error; }

  /// Seconds the scene build took.
  double buildSeconds() const { return BuildSeconds; }

  /// One segment (rtcOccluded1).
  bool occluded(const ShadowSegment& segment) const;

  /// Up to PacketSize segments at once (rtcOccluded4, 8 or 16, the narrowest that holds
  /// them): blocked[k] for segments[k].
  void occluded(const ShadowSegment* segments, int count, bool* blocked) const;

  static constexpr int PacketSize = 16;

private:
  struct Impl;
  std::unique_ptr<Impl> TheImpl;
  std::string Error;
  double BuildSeconds = 0;
};

} // namespace sr
