// RadiometryTable: the small text table that gives a user's mesh its light and its
// materials. A mesh from a file (.obj, .stl, .ply, .vtk, .vtp) carries no emission or
// reflectance, only ids: a group or material id per cell, or the cells' order. One row
// per id (or per range of cell ids) says what those cells emit and reflect.
//
// Format (CSV, one row per line; '#' starts a comment; blank lines are ignored):
//
//   key, name, emission, reflectance
//   0,   floor, 0,           0.55 0.5 0.45
//   3,   lamp,  12 11.5 10,  0.8
//   100-199, shelf, 0, 0.7        (a range: keys 100 to 199, ends included)
//   *,   rest,  0,           0.5  (every cell no other row names)
//
// - key: an integer (a value of the mesh's id array, or a cell id), a range "a-b", or
//   "*". A header row whose key is "key" is skipped.
// - name: a label for the reader and for messages; not used otherwise.
// - emission: 1 (grey) or 3 (RGB) numbers, space-separated, finite and >= 0.
// - reflectance: 1 or 3 numbers in [0, 1).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace sr
{

struct RadiometryRow
{
  std::int64_t first = 0;   ///< keys first..last (both included)
  std::int64_t last = 0;
  bool everythingElse = false; ///< the "*" row
  std::string name;
  double emission[3] = { 0, 0, 0 };
  double reflectance[3] = { 0, 0, 0 };
  int line = 0; ///< line number in the text, for messages
};

struct RadiometryTable
{
  std::vector<RadiometryRow> rows;
};

/// Parses `text`. False, with a message naming the line, on a malformed row: a wrong
/// field count, a key that is no integer, range or "*", numbers that are not 1 or 3
/// finite values, negative emission, reflectance outside [0, 1), keys in two rows, two
/// "*" rows, or no row at all.
bool parseRadiometryTable(const std::string& text, RadiometryTable& table, std::string& error);

/// Emission and reflectance (3 values per cell) for cells with keys `keys`. False, with
/// a message, when a cell's key is in no row and there is no "*" row, or when a row
/// (other than "*") matches no cell: a name or id the table has and the mesh has not
/// is a mistake, not a default.
bool assignRadiometry(const RadiometryTable& table, const std::vector<std::int64_t>& keys,
  std::vector<double>& emission, std::vector<double>& reflectance, std::string& error);

} // namespace sr
