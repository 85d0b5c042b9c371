// raster_lines.cpp again, compiled with -mfma: the fused a·b + c that
// llvmpipe's JIT uses on a CPU with FMA. Only called where the CPU has it.
#define LL_RASTER_FMA 1
#include "raster_lines.cpp"
