#include "float_ops.h"

namespace ll::ref {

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
