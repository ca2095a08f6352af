/*
 * bvh_descriptor.h: the 128-bit BVH resource descriptor (T#), RDNA2 fields.
 *
 * Source: docs/instruction.md §3 (PAL sq_bvh_rsrc_t; RDNA3.5 ISA Table 54).
 * Absolute bit positions over the four dwords d0..d3 (bit b lives in d[b / 32], bit b % 32):
 *
 *   39:0    base_address          VA >> 8 (256-byte aligned)
 *   54:53   box_sorting_heuristic RDNA3 only; reserved on RDNA2 (read but unused here)
 *   62:55   box_grow_value        ULP-style growth of the box test's far distance (§6.2)
 *   63      box_sort_en           sort the four box results (§6.3)
 *   105:64  size                  number of 64-byte nodes - 1, for bounds checking
 *   119     pointer_flags         RDNA3 only (ignored: this is an RDNA2 model)
 *   120     triangle_return_mode  0: {t_num, t_den, triangle_id, hit_status}; 1: {.., I, J}
 *   122:121 llc_noalloc           cache policy, no functional effect
 *   123     big_page              TLB hint, no functional effect
 *   127:124 type                  must be 8
 */
#ifndef BVH_DESCRIPTOR_H
#define BVH_DESCRIPTOR_H

#include "bvh_platform.h"

#define BVH_DESC_BASE_ADDRESS_LO_BIT 0
#define BVH_DESC_BOX_HEURISTIC_BIT 53
#define BVH_DESC_BOX_GROW_BIT 55
#define BVH_DESC_BOX_SORT_BIT 63
#define BVH_DESC_SIZE_BIT 64
#define BVH_DESC_POINTER_FLAGS_BIT 119
#define BVH_DESC_TRIANGLE_RETURN_MODE_BIT 120
#define BVH_DESC_LLC_NOALLOC_BIT 121
#define BVH_DESC_BIG_PAGE_BIT 123
#define BVH_DESC_TYPE_BIT 124
#define BVH_DESC_TYPE_BVH 8u

/* gpurt's RayTracingBoxGrowthNumUlpsDefault (§3, "What real drivers program"). */
#define BVH_DESC_BOX_GROW_DEFAULT 6u

typedef struct BvhDescriptor {
    bvh_u64 base_address; /* in 256-byte units */
    bvh_u64 size;         /* number of 64-byte nodes - 1 (42 bits) */
    bvh_u32 box_grow;     /* 0..255 */
    bvh_u32 box_sort;     /* 0 or 1 */
    bvh_u32 box_heuristic;
    bvh_u32 pointer_flags;
    bvh_u32 triangle_return_mode;
    bvh_u32 llc_noalloc;
    bvh_u32 big_page;
    bvh_u32 type;
} BvhDescriptor;

/* Reads `width` bits starting at absolute bit `bit` (the field must not straddle dwords
 * except where handled by the caller). */
BVH_FN bvh_u32 bvh_desc_bits(const bvh_u32 words[4], bvh_u32 bit, bvh_u32 width) {
    bvh_u32 mask = width >= 32u ? 0xffffffffu : ((1u << width) - 1u);
    return (words[bit / 32u] >> (bit % 32u)) & mask;
}

BVH_FN BvhDescriptor bvh_descriptor_decode(const bvh_u32 words[4]) {
    BvhDescriptor desc;
    desc.base_address = (bvh_u64)words[0] | ((bvh_u64)(words[1] & 0xffu) << 32);
    desc.size = (bvh_u64)words[2] | ((bvh_u64)(words[3] & 0x3ffu) << 32);
    desc.box_heuristic = bvh_desc_bits(words, BVH_DESC_BOX_HEURISTIC_BIT, 2u);
    desc.box_grow = bvh_desc_bits(words, BVH_DESC_BOX_GROW_BIT, 8u);
    desc.box_sort = bvh_desc_bits(words, BVH_DESC_BOX_SORT_BIT, 1u);
    desc.pointer_flags = bvh_desc_bits(words, BVH_DESC_POINTER_FLAGS_BIT, 1u);
    desc.triangle_return_mode = bvh_desc_bits(words, BVH_DESC_TRIANGLE_RETURN_MODE_BIT, 1u);
    desc.llc_noalloc = bvh_desc_bits(words, BVH_DESC_LLC_NOALLOC_BIT, 2u);
    desc.big_page = bvh_desc_bits(words, BVH_DESC_BIG_PAGE_BIT, 1u);
    desc.type = bvh_desc_bits(words, BVH_DESC_TYPE_BIT, 4u);
    return desc;
}

BVH_FN void bvh_descriptor_encode(const BvhDescriptor* desc, bvh_u32 words[4]) {
    words[0] = (bvh_u32)desc->base_address;
    words[1] = ((bvh_u32)(desc->base_address >> 32) & 0xffu) |
               ((desc->box_heuristic & 3u) << (BVH_DESC_BOX_HEURISTIC_BIT - 32)) |
               ((desc->box_grow & 0xffu) << (BVH_DESC_BOX_GROW_BIT - 32)) |
               ((desc->box_sort & 1u) << (BVH_DESC_BOX_SORT_BIT - 32));
    words[2] = (bvh_u32)desc->size;
    words[3] = ((bvh_u32)(desc->size >> 32) & 0x3ffu) |
               ((desc->pointer_flags & 1u) << (BVH_DESC_POINTER_FLAGS_BIT - 96)) |
               ((desc->triangle_return_mode & 1u) << (BVH_DESC_TRIANGLE_RETURN_MODE_BIT - 96)) |
               ((desc->llc_noalloc & 3u) << (BVH_DESC_LLC_NOALLOC_BIT - 96)) |
               ((desc->big_page & 1u) << (BVH_DESC_BIG_PAGE_BIT - 96)) |
               ((desc->type & 0xfu) << (BVH_DESC_TYPE_BIT - 96));
}

/* The descriptor AMD's drivers program for RDNA2 (§3: PAL CreateBvhSrds, AMD's Cycles
 * kernels): base 0, grow 6, sort on, barycentric return mode, type 8. */
BVH_FN BvhDescriptor bvh_descriptor_default(bvh_u64 size) {
    BvhDescriptor desc;
    desc.base_address = 0u;
    desc.size = size;
    desc.box_grow = BVH_DESC_BOX_GROW_DEFAULT;
    desc.box_sort = 1u;
    desc.box_heuristic = 0u;
    desc.pointer_flags = 0u;
    desc.triangle_return_mode = 1u;
    desc.llc_noalloc = 0u;
    desc.big_page = 0u;
    desc.type = BVH_DESC_TYPE_BVH;
    return desc;
}

#endif /* BVH_DESCRIPTOR_H */
