// A scope guard for the speed of small networks, used by every training loop in deep/.
#pragma once

namespace rl::deep {

// Flushes subnormal floating-point numbers to zero on this thread while it lives (x86: the FTZ
// and DAZ bits of MXCSR; elsewhere it does nothing), and restores the previous mode after.
// Why: parameters whose gradient stays 0 (a dead ReLU unit) have Adam moments that decay
// geometrically (m ← 0.9 m) into the subnormal range after a few thousand steps, and every
// arithmetic operation on a subnormal costs ~100 cycles. Measured on CartPole (4-64-64-2, batch 64,
// -march=native): 9,200 steps/s without, 14,900 with, and the same learning curve. Values below
// 2.2e-308 become 0; nothing a network computes depends on them.
class FlushDenormals {
 public:
  FlushDenormals();
  ~FlushDenormals();
  FlushDenormals(const FlushDenormals&) = delete;
  FlushDenormals& operator=(const FlushDenormals&) = delete;

 private:
  unsigned int saved_ = 0;
};

}  // namespace rl::deep
