/* snm_solve_batch_n3 on 8 lanes (avx512f) for snmotion._native: see _lanes.h */
#define SNM_LANES 8
#define SNM_TARGET "avx512f"
#define SNM_SOURCE "snm_n3.c"
#define snm_solve_n3 snm_l8_solve_n3
#define snm_solve_batch_n3 snm_l8_solve_batch_n3
#define snm_family_member_n3 snm_l8_family_member_n3
#define snm_map_family_member_n3 snm_l8_map_family_member_n3
#define snm_decompose_n3 snm_l8_decompose_n3
#include "_lanes.h"
