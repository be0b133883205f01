#include "ShaftInspection.h"

#include "transport/Transport.h" // Transport::backFacing, the engine's one facing test

namespace sr
{

ShaftInspection inspectShaft(
  const Scene& scene, const ReferencePatches& emitter, const ReferencePatches& receiver)
{
  ShaftInspection out;
  out.bvh.build(scene);
  const int e = *emitter.begin(), r = *receiver.begin();
  const bool single = emitter.size() == 1 && receiver.size() == 1;
  if (single && !Transport::backFacing(scene, e, r))
  {
    out.shaft = formPatchShaft(scene.patches()[e], scene.patches()[r], scene.selfHitOffset());
  }
  else
  {
    Box boxA, boxB;
    for (int p : emitter)
    {
      boxA.expand(scene.patches()[p].box);
    }
    for (int p : receiver)
    {
      boxB.expand(scene.patches()[p].box);
    }
    out.shaft = formShaft(boxA, boxB, scene.selfHitOffset());
  }
  ReferencePatches references = emitter;
  references.insert(receiver.begin(), receiver.end());
  buildCandidateList(out.shaft, out.bvh, scene, references, out.candidates, &out.visited);
  return out;
}

} // namespace sr
