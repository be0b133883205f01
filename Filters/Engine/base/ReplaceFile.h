// ReplaceFile: writes a file so that a failure never leaves a truncated one. The content
// goes to a temporary beside the target (same folder: the rename is atomic and never
// crosses devices), which replaces the target only when the writer returned normally;
// on any exception the temporary is removed and the earlier file is left as it was.
// Used by the form-factor export and the occupancy grid's .vdb writer.
#pragma once

#include <cstdio>
#include <exception>
#include <string>
#include <unistd.h>

namespace sr
{

/// Calls write(temporaryName), which must throw on any failure (a checked stream, say),
/// then renames the temporary over `fileName`. On failure `error` is
/// `failurePrefix + fileName + ": " + what()` (or the rename's message) and it returns false.
template <typename Writer>
bool replaceFile(
  const std::string& fileName, const std::string& failurePrefix, Writer write, std::string& error)
{
  const std::string temporary = fileName + ".tmp" + std::to_string(::getpid());
  try
  {
    write(temporary);
  }
  catch (const std::exception& e)
  {
    std::remove(temporary.c_str());
    error = failurePrefix + fileName + ": " + e.what();
    return false;
  }
  if (std::rename(temporary.c_str(), fileName.c_str()) != 0)
  {
    std::remove(temporary.c_str());
    error = "cannot rename " + temporary + " to " + fileName;
    return false;
  }
  return true;
}

} // namespace sr
