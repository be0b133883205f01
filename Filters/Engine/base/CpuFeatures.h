// CpuFeatures: what the processor running the engine offers, and the vector types of the
// few loops compiled for AVX beside their plain versions (the package runs on any x86-64:
// each AVX loop is called only where haveAvx() says so).
#pragma once

#if defined(__GNUC__) && (defined(__x86_64__) || defined(__i386__))
#define SR_X86_VECTORS 1
#else
#define SR_X86_VECTORS 0
#endif

namespace sr
{

/// Whether the processor has AVX (false off x86).
inline bool haveAvx()
{
#if SR_X86_VECTORS
  // __builtin_cpu_init first: safe even if a static initialiser gets here before
  // libgcc's own has run.
  static const bool avx = (__builtin_cpu_init(), __builtin_cpu_supports("avx"));
  return avx;
#else
  return false;
#endif
}

#if SR_X86_VECTORS
/// Four doubles, and four lanes' conditions (all ones where it holds, else zeros).
typedef double Quad __attribute__((vector_size(32)));
typedef long long QuadMask __attribute__((vector_size(32)));

// One sign bit a lane (vmovmskpd): a lane's mask is all ones or all zeros. By reference:
// a 32-byte vector passed by value would cross a function boundary in an AVX register,
// which code built without AVX cannot do. Functions of their own, not lambdas: clang does
// not give a lambda the target of the function around it.
__attribute__((target("avx"), always_inline)) inline int laneBits(const QuadMask& m)
{
  return __builtin_ia32_movmskpd256((Quad)m);
}
__attribute__((target("avx"), always_inline)) inline bool allLanes(const QuadMask& m)
{
  return laneBits(m) == 0xF;
}
__attribute__((target("avx"), always_inline)) inline bool anyLane(const QuadMask& m)
{
  return laneBits(m) != 0;
}
#endif

} // namespace sr
