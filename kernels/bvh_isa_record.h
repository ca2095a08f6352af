/*
 * bvh_isa_record.h: the layout of one instruction as the isa_eval kernel receives it, shared
 * by the kernel and its host callers (written once, like the node layouts).
 *
 * A record is 64 words: the node memory of the instruction (a box32 node's 128 bytes at word
 * 0), the T# (4 words), the VGPR operands in the A16 = 0 form (11 words), a flags word, the
 * two LOD operands, the model options word and the acceptance policy's three approxParams
 * words (0: the paper's rule). The kernel writes 8 words per record: result[4] then
 * approx[4].
 */
#ifndef BVH_ISA_RECORD_H
#define BVH_ISA_RECORD_H

#define BVH_ISA_RECORD_WORDS 64u
#define BVH_ISA_RECORD_MEMORY_WORD 0u /* 32 words of node memory */
#define BVH_ISA_RECORD_MEMORY_WORDS 32u
#define BVH_ISA_RECORD_TSHARP_WORD 32u /* 4 words */
#define BVH_ISA_RECORD_VGPR_WORD 36u   /* 11 words */
#define BVH_ISA_RECORD_FLAGS_WORD 47u
#define BVH_ISA_RECORD_LOD_WORD 48u     /* lod_tan, lod_width */
#define BVH_ISA_RECORD_OPTIONS_WORD 50u /* the model options, BVH_OPTION_* (bvh_intersect.h) */
#define BVH_ISA_RECORD_POLICY_WORD 51u  /* lod policy, param, random (docs/lod_policies.md) */
#define BVH_ISA_RECORD_OUTPUT_WORDS 8u

#define BVH_ISA_FLAG_LOD 1u /* run image_bvh_intersect_ray_lod */

#endif /* BVH_ISA_RECORD_H */
