/* The generated solver SNM_SOURCE compiled once more for snmotion._native with
 * SNM_LANES lanes and the SNM_TARGET instructions (GCC on x86-64; elsewhere the
 * unit is empty and the extension keeps the portable two-lane batch).  The
 * including file (_lanes<W>_n<N>.c) renames the public functions snm_l<W>_*,
 * so that they link beside the default build; _native.c calls
 * snm_l<W>_solve_batch_n<N> only when the CPU has the instructions
 * (__builtin_cpu_supports).  -DSNM_NO_WIDE_LANES leaves them out (the sanitizer
 * build of the tests: the same printed statements as the default two lanes). */
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && !defined(SNM_NO_WIDE_LANES)
/* (a #pragma does not expand macros; _Pragma of a stringised argument does) */
#define SNM_PRAGMA_STR(x) _Pragma(#x)
#define SNM_TARGET_PRAGMA(t) SNM_PRAGMA_STR(GCC target(t))
SNM_TARGET_PRAGMA(SNM_TARGET)
#pragma GCC optimize("fp-contract=off")   /* no FMA whatever the flags: bitwise the single solve */
#include SNM_SOURCE
#else
typedef int snm_lanes_empty;   /* ISO C: a translation unit declares something */
#endif
