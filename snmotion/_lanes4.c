/* snm_solve_batch_n3 on 4 lanes for snmotion._native: the generated n = 3 solver
 * compiled once more with SNM_LANES 4 and the avx2 instructions (GCC on x86-64;
 * elsewhere this unit is empty and the extension keeps the portable batch).
 * Its public functions are renamed snm_l4_*, so they link beside the
 * default build; _native.c calls snm_l4_solve_batch_n3 only when the CPU has
 * avx2 (__builtin_cpu_supports). */
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#pragma GCC target("avx2")
#pragma GCC optimize("fp-contract=off")   /* no FMA whatever the flags: bitwise the single solve */
#define SNM_LANES 4
#define snm_solve_n3 snm_l4_solve_n3
#define snm_solve_batch_n3 snm_l4_solve_batch_n3
#define snm_family_member_n3 snm_l4_family_member_n3
#define snm_map_family_member_n3 snm_l4_map_family_member_n3
#define snm_decompose_n3 snm_l4_decompose_n3
#include "snm_n3.c"
#else
typedef int snm_l4_empty;   /* ISO C: a translation unit declares something */
#endif
