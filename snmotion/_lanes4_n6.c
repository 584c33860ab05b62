/* snm_solve_batch_n6 on 4 lanes (avx2) for snmotion._native: see _lanes.h */
#define SNM_LANES 4
#define SNM_TARGET "avx2"
#define SNM_SOURCE "snm_n6.c"
#define snm_solve_n6 snm_l4_solve_n6
#define snm_solve_batch_n6 snm_l4_solve_batch_n6
#define snm_family_member_n6 snm_l4_family_member_n6
#define snm_map_family_member_n6 snm_l4_map_family_member_n6
#define snm_decompose_n6 snm_l4_decompose_n6
#include "_lanes.h"
