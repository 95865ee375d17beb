#pragma once
// Flush-to-zero and denormals-are-zero for the scope of a tracing task. Embree
// asks for both on every thread that traces (Embree 3 manual, "Performance
// Recommendations": the MXCSR's FTZ and DAZ modes): denormal arithmetic in
// traversal is slow. Every tile runs in this mode, whichever thread takes it
// (the calling thread too), so the mode cannot make the image depend on the
// schedule. The previous mode is restored because TBB's worker threads are
// shared with the rest of the process.
#if defined(__SSE__) || defined(_M_X64)
#include <pmmintrin.h>
#include <xmmintrin.h>
#endif

namespace duo::raytrace {

class ScopedFlushDenormals {
 public:
#if defined(__SSE__) || defined(_M_X64)
  ScopedFlushDenormals() : saved_(_mm_getcsr()) {
    _MM_SET_FLUSH_ZERO_MODE(_MM_FLUSH_ZERO_ON);
    _MM_SET_DENORMALS_ZERO_MODE(_MM_DENORMALS_ZERO_ON);
  }
  ~ScopedFlushDenormals() { _mm_setcsr(saved_); }

 private:
  unsigned int saved_;
#else
  // Not x86: there is no MXCSR to set; the scope does nothing.
  ScopedFlushDenormals() = default;
#endif
  ScopedFlushDenormals(const ScopedFlushDenormals&) = delete;
  ScopedFlushDenormals& operator=(const ScopedFlushDenormals&) = delete;
};

}  // namespace duo::raytrace
