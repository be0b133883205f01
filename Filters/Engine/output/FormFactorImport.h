// FormFactorImport: a view-factor file this engine wrote (Matrix Market), read back so
// that a solve starts from it instead of integrating every pair: a thermal model's
// factors computed once, its temperatures changed in later runs. The file must
// describe the scene it is read for, patch by patch (cell id and area), or it is
// refused.
#pragma once

#include "base/RadiosityTypes.h"
#include "output/FormFactorExport.h"
#include "scene/Scene.h"

#include <memory>
#include <string>

namespace sr
{

/// The matrix of `fileName` as a kept matrix for `scene` (RadiosityOptions::reuseMatrix,
/// its fingerprint `fingerprint`), with the exported patches `patches`
/// (formFactorPatches of the scene: obstructions have no row, and get none). Each
/// factor's error is its float rounding alone: the file keeps no estimate. Null with
/// `error` set (naming the line) when the file cannot be read, is not this engine's
/// Matrix Market, or its patches are not the scene's (count, cell ids, areas to 1e-6).
std::shared_ptr<const KeptMatrix> readFormFactors(const std::string& fileName, const Scene& scene,
  const FormFactorPatches& patches, std::uint64_t fingerprint, std::string& error);

} // namespace sr
