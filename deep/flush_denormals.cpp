#include "deep/flush_denormals.hpp"

#if defined(__SSE__) || defined(__x86_64__)
#include <xmmintrin.h>
#define RL_HAVE_MXCSR 1
#else
#define RL_HAVE_MXCSR 0
#endif

namespace rl::deep {

#if RL_HAVE_MXCSR
FlushDenormals::FlushDenormals() : saved_(_mm_getcsr()) {
  _mm_setcsr(saved_ | 0x8040u);  // FTZ (bit 15): subnormal results → 0; DAZ (bit 6): inputs → 0
}
FlushDenormals::~FlushDenormals() {
  _mm_setcsr(saved_);
}
#else
FlushDenormals::FlushDenormals() = default;
FlushDenormals::~FlushDenormals() = default;
#endif

}  // namespace rl::deep
