/* snm_solve_batch_n3 on 8 lanes for snmotion._native: the generated n = 3 solver
 * compiled once more with SNM_LANES 8 and the avx512f instructions (GCC on x86-64;
 * elsewhere this unit is empty and the extension keeps the portable batch).
 * Its public functions are renamed snm_l8_*, so they link beside the
 * default build; _native.c calls snm_l8_solve_batch_n3 only when the CPU has
 * avx512f (__builtin_cpu_supports). */
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#pragma GCC target("avx512f")
#pragma GCC optimize("fp-contract=off")   /* no FMA whatever the flags: bitwise the single solve */
#define SNM_LANES 8
#define snm_solve_n3 snm_l8_solve_n3
#define snm_solve_batch_n3 snm_l8_solve_batch_n3
#define snm_family_member_n3 snm_l8_family_member_n3
#define snm_map_family_member_n3 snm_l8_map_family_member_n3
#define snm_decompose_n3 snm_l8_decompose_n3
#include "snm_n3.c"
#else
typedef int snm_l8_empty;   /* ISO C: a translation unit declares something */
#endif
