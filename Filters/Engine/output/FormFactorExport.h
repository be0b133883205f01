// FormFactorExport: the view-factor matrix among patches, with areas and emissivities,
// written for thermal tools. Two formats:
//
// - View3D text ("format 0" of G. Walton's View3D 3.x, NIST; SaveF0 in its savevf.c,
//   read back by ReadF0s/ReadF0t in readvf.c): a header line
//   "<program> <version> <format> <encl> <didemit> <nSrf>" padded with blanks to 30
//   characters, then one line of nSrf areas, nSrf lines of nSrf view factors F(i -> j)
//   (row i = from patch i), and one line of nSrf emissivities. View3D's readers take
//   the header with fgets and sscanf("%s %s %d %d %d %d") and every number with
//   fscanf("%f"), so whitespace separates and any float notation is read. Our variant:
//   program "ShaftRadiosity", format 0, didemit 0 (the factors are geometric, not
//   View3D's emissivity-scaled "script F"), encl as the caller says (1 for a scene the
//   user declared closed or the solve proved closed), and every number with 9
//   significant digits where View3D writes %.6f factors, %g areas and %.3f
//   emissivities: small factors of a fine mesh keep their digits instead of printing
//   as 0.000000.
// - Matrix Market (NIST), "coordinate real general": the non-zero F(i -> j), 1-based,
//   after a comment header that gives each patch's input cell, area and emissivity
//   ("% patch <k> <cell> <area> <emissivity>"). scipy.io.mmread reads it.
//
// Emissivity = 1 - reflectance (Kirchhoff, for opaque grey diffuse surfaces), the mean
// over the colour channels when the reflectance is RGB.
//
// Both are written from the matrix's sparse rows, one row at a time: View3D's dense rows
// print the zeros the rows leave out, without an n x n array in memory.
//
// Files are written to a temporary name in the target's folder through a stream that
// throws on any failure (closing included) and renamed on success, as the .vdb writer
// does (OccupancyVoxelizer::write): a failed write leaves no partial file and an earlier
// file untouched.
#pragma once

#include "base/SparseMatrix.h"

#include <cstdint>
#include <string>
#include <vector>

namespace sr
{

class Scene;

enum class FormFactorFormat
{
  Automatic = 0,    ///< from the file name: ".mtx" Matrix Market, anything else View3D
  View3DText = 1,   ///< View3D's text output format (format 0)
  MatrixMarket = 2, ///< sparse coordinate real general
};

/// Per patch, in the engine's patch order (row and column k of the matrix).
struct FormFactorPatches
{
  std::vector<double> area;
  std::vector<double> emissivity;  ///< 1 - reflectance (channel mean)
  std::vector<std::int64_t> cell;  ///< output cell id: firstCell + the patch's input polygon
  std::vector<int> patch;          ///< the scene's patch each row and column is
  /// The estimated error of each row's sum, the sum of its factors' error estimates
  /// (RadiosityResult::rowSumError; -1 where unknown); empty where none was given.
  std::vector<double> rowSumError;
};

/// Areas, emissivities and cell ids of the scene's patches but its obstructions, which
/// take no part in the exchange (as in View3D); `firstCell` is the cell id of the first
/// input polygon (vertices and lines come before polygons in VTK's order).
FormFactorPatches formFactorPatches(const Scene& scene, std::int64_t firstCell);

/// The rows and columns of `patches` (FormFactorPatches::patch) out of the solve's
/// matrix A_i F_ij, for a scene with obstructions (values only, no errors).
SparseMatrix exportedSubmatrix(const FormFactorPatches& patches, const SparseMatrix& areaFormFactors);

/// Merges the exported patches that share a `group` value (one per exported patch, in
/// the order of `patches`) into one row and column each, in the order groups first
/// appear: A F adds over the members (rows and columns summed, the members' factors to
/// each other staying on the diagonal), areas add, emissivities and row-sum errors are
/// area-weighted (an unknown member's error makes the group's unknown), and a group
/// keeps its first member's cell id. View3D's surfaces: the patches of one
/// surface number, and the surfaces combined with it (cmb).
void groupPatches(const std::vector<std::int64_t>& group, FormFactorPatches& patches,
  SparseMatrix& areaFormFactors);

/// The companion table of a form-factor file, since View3D's format has no place for it:
/// `fileName` + ".rows.csv", a header and one line per row: the row (1-based), its output
/// cell id, area, emissivity, row sum, sky remainder (1 less the row sum, at least 0) and
/// the row sum's estimated error (-1 where unknown), written as writeFormFactors writes
/// (never a truncated file). False with `error` set when it cannot be written.
bool writeRowTable(const std::string& fileName, const FormFactorPatches& patches,
  const SparseMatrix& areaFormFactors, std::string& error);

/// Automatic resolved by the file name's extension (".mtx", any case).
FormFactorFormat resolveFormFactorFormat(FormFactorFormat format, const std::string& fileName);

/// Empty when `fileName` can be written: its folder exists and it is no folder itself.
/// Otherwise the reason, for the user.
std::string checkFormFactorFileName(const std::string& fileName);

/// Writes F(i -> j) = areaFormFactors(i, j) / area[i] with the patches' areas and
/// emissivities (n = patches.area.size()). False with `error` set when the input is
/// inconsistent or the file cannot be written.
bool writeFormFactors(const std::string& fileName, FormFactorFormat format,
  const FormFactorPatches& patches, const SparseMatrix& areaFormFactors, bool enclosure,
  std::string& error);

} // namespace sr
