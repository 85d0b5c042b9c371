#include "float_ops.h"

#if defined(__x86_64__) || defined(__i386__)
#include <xmmintrin.h>
#endif

namespace ll::ref {

// MXCSR's FTZ (bit 15) and DAZ (bit 6) on x86; FPCR's FZ (bit 24) on AArch64.
FlushDenormals::FlushDenormals() {
#if defined(__x86_64__) || defined(__i386__)
    saved_ = _mm_getcsr();
    _mm_setcsr(static_cast<unsigned>(saved_) | 0x8040u);
#elif defined(__aarch64__)
    __asm__ volatile("mrs %0, fpcr" : "=r"(saved_));
    __asm__ volatile("msr fpcr, %0" ::"r"(saved_ | (1ul << 24)));
#endif
}

FlushDenormals::~FlushDenormals() {
#if defined(__x86_64__) || defined(__i386__)
    _mm_setcsr(static_cast<unsigned>(saved_));
#elif defined(__aarch64__)
    __asm__ volatile("msr fpcr, %0" ::"r"(saved_));
#endif
}

bool cpu_has_fma() {
    static const bool has = [] {
#if defined(__x86_64__) || defined(__i386__)
        __builtin_cpu_init();
        return __builtin_cpu_supports("fma") != 0;
#elif defined(__aarch64__)
        return true;  // every AArch64 CPU has fused multiply-add
#else
        return false;
#endif
    }();
    return has;
}

}  // namespace ll::ref
