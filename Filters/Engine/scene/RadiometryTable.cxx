#include "scene/RadiometryTable.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace sr
{
namespace
{

std::string trim(const std::string& s)
{
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos)
  {
    return {};
  }
  const auto e = s.find_last_not_of(" \t\r\n");
  return s.substr(b, e - b + 1);
}

bool parseInteger(const std::string& s, std::int64_t& value)
{
  if (s.empty())
  {
    return false;
  }
  char* end = nullptr;
  errno = 0;
  const long long v = std::strtoll(s.c_str(), &end, 10);
  if (errno != 0 || end != s.c_str() + s.size())
  {
    return false;
  }
  value = v;
  return true;
}

bool parseKey(const std::string& key, RadiometryRow& row)
{
  if (key == "*")
  {
    row.everythingElse = true;
    return true;
  }
  // A range "a-b": the dash after the first character (a key may be negative).
  const auto dash = key.find('-', 1);
  if (dash != std::string::npos)
  {
    return parseInteger(trim(key.substr(0, dash)), row.first) &&
      parseInteger(trim(key.substr(dash + 1)), row.last) && row.first <= row.last;
  }
  if (!parseInteger(key, row.first))
  {
    return false;
  }
  row.last = row.first;
  return true;
}

/// 1 or 3 finite numbers, separated by spaces; one is broadcast to three.
bool parseValues(const std::string& field, double out[3])
{
  std::istringstream in(field);
  std::vector<double> values;
  std::string word;
  while (in >> word)
  {
    char* end = nullptr;
    const double v = std::strtod(word.c_str(), &end);
    if (end != word.c_str() + word.size() || !std::isfinite(v))
    {
      return false;
    }
    values.push_back(v);
  }
  if (values.size() != 1 && values.size() != 3)
  {
    return false;
  }
  for (int c = 0; c < 3; ++c)
  {
    out[c] = values[values.size() == 1 ? 0 : c];
  }
  return true;
}

std::string where(int line)
{
  return "radiometry table, line " + std::to_string(line) + ": ";
}

} // namespace

namespace
{

/// A line's comma-separated fields, trimmed; a trailing comma gives an empty last one.
std::vector<std::string> splitFields(const std::string& content)
{
  std::vector<std::string> fields;
  std::stringstream fs(content);
  std::string f;
  while (std::getline(fs, f, ','))
  {
    fields.push_back(trim(f));
  }
  if (content.back() == ',')
  {
    fields.emplace_back();
  }
  return fields;
}

/// One row from its four fields: key, name, emission, reflectance, each in range.
bool parseRow(const std::vector<std::string>& fields, const std::string& content, int line,
  RadiometryRow& row, std::string& error)
{
  if (fields.size() != 4)
  {
    error = where(line) + "expected 4 fields (key, name, emission, reflectance), found " +
      std::to_string(fields.size()) + " in '" + content + "'";
    return false;
  }
  row.line = line;
  row.name = fields[1];
  if (!parseKey(fields[0], row))
  {
    error = where(line) + "key '" + fields[0] + "' is no integer, range a-b (a <= b) or *";
    return false;
  }
  if (!parseValues(fields[2], row.emission))
  {
    error = where(line) + "emission '" + fields[2] + "' is not 1 or 3 finite numbers";
    return false;
  }
  if (!parseValues(fields[3], row.reflectance))
  {
    error = where(line) + "reflectance '" + fields[3] + "' is not 1 or 3 finite numbers";
    return false;
  }
  for (int c = 0; c < 3; ++c)
  {
    if (row.emission[c] < 0)
    {
      error = where(line) + "emission must not be negative";
      return false;
    }
    if (row.reflectance[c] < 0 || row.reflectance[c] >= 1)
    {
      error = where(line) + "reflectance must lie in [0, 1)";
      return false;
    }
  }
  return true;
}

/// A row may be added: at most one '*' row, and no two key ranges overlap.
bool fitsTheTable(const RadiometryTable& table, const RadiometryRow& row,
  const std::string& key, std::string& error)
{
  for (const RadiometryRow& other : table.rows)
  {
    if (row.everythingElse && other.everythingElse)
    {
      error = where(row.line) + "a second '*' row";
      return false;
    }
    if (!row.everythingElse && !other.everythingElse && row.first <= other.last &&
      other.first <= row.last)
    {
      error = where(row.line) + "key " + key + " overlaps line " + std::to_string(other.line);
      return false;
    }
  }
  return true;
}

} // namespace

bool parseRadiometryTable(const std::string& text, RadiometryTable& table, std::string& error)
{
  table.rows.clear();
  std::istringstream in(text);
  std::string raw;
  int line = 0;
  while (std::getline(in, raw))
  {
    ++line;
    const std::string content = trim(raw.substr(0, raw.find('#')));
    if (content.empty())
    {
      continue;
    }
    const std::vector<std::string> fields = splitFields(content);
    if (!fields.empty() && fields[0] == "key")
    {
      continue; // the header row
    }
    RadiometryRow row;
    if (!parseRow(fields, content, line, row, error) || !fitsTheTable(table, row, fields[0], error))
    {
      return false;
    }
    table.rows.push_back(row);
  }
  if (table.rows.empty())
  {
    error = "radiometry table: no rows";
    return false;
  }
  return true;
}

bool assignRadiometry(const RadiometryTable& table, const std::vector<std::int64_t>& keys,
  std::vector<double>& emission, std::vector<double>& reflectance, std::string& error)
{
  // Rows by first key, so that each cell finds its row by binary search.
  std::vector<const RadiometryRow*> sorted;
  const RadiometryRow* everythingElse = nullptr;
  for (const RadiometryRow& row : table.rows)
  {
    if (row.everythingElse)
    {
      everythingElse = &row;
    }
    else
    {
      sorted.push_back(&row);
    }
  }
  std::sort(sorted.begin(), sorted.end(),
    [](const RadiometryRow* a, const RadiometryRow* b) { return a->first < b->first; });
  std::vector<char> used(sorted.size(), 0);
  emission.assign(keys.size() * 3, 0.0);
  reflectance.assign(keys.size() * 3, 0.0);
  for (std::size_t i = 0; i < keys.size(); ++i)
  {
    const std::int64_t key = keys[i];
    auto it = std::upper_bound(sorted.begin(), sorted.end(), key,
      [](std::int64_t k, const RadiometryRow* row) { return k < row->first; });
    const RadiometryRow* row = nullptr;
    if (it != sorted.begin() && key <= (*(it - 1))->last)
    {
      row = *(it - 1);
      used[static_cast<std::size_t>(it - 1 - sorted.begin())] = 1;
    }
    else if (everythingElse)
    {
      row = everythingElse;
    }
    else
    {
      error = "cell " + std::to_string(i) + " has key " + std::to_string(key) +
        ", which no row of the radiometry table names (add a row, or a '*' row for the rest)";
      return false;
    }
    std::copy(row->emission, row->emission + 3, emission.begin() + 3 * i);
    std::copy(row->reflectance, row->reflectance + 3, reflectance.begin() + 3 * i);
  }
  for (std::size_t r = 0; r < sorted.size(); ++r)
  {
    if (!used[r])
    {
      error = "radiometry table, line " + std::to_string(sorted[r]->line) + " ('" +
        sorted[r]->name + "'): no cell has this key; the mesh has no such group or id";
      return false;
    }
  }
  return true;
}

} // namespace sr
