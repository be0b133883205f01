// CpuFeatures: what the processor running the engine offers, for the few loops compiled
// for AVX alongside their plain versions (the package runs on any x86-64).
#pragma once

namespace sr
{

/// Whether the processor has AVX (false off x86).
inline bool haveAvx()
{
#if defined(__GNUC__) && (defined(__x86_64__) || defined(__i386__))
  // __builtin_cpu_init first: safe even if a static initialiser gets here before
  // libgcc's own has run.
  static const bool avx = (__builtin_cpu_init(), __builtin_cpu_supports("avx"));
  return avx;
#else
  return false;
#endif
}

} // namespace sr
