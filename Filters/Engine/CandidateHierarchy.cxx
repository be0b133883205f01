#include "CandidateHierarchy.h"

#include <algorithm>
#include <iterator>
#include <vector>

namespace sr
{

void buildCandidateHierarchy(const CandidateList& list, CandidateHierarchy& out)
{
  std::vector<Box> boxes;
  boxes.reserve(list.size());
  for (const Candidate& c : list)
  {
    boxes.push_back(c.box);
  }
  // Leaves of up to 4: a box test per candidate is cheap next to a level of the tree.
  out.tree.build(std::move(boxes), 4);
  std::fill(std::begin(out.cached), std::end(out.cached), -1);
  out.built = true;
}

} // namespace sr
