/*
 * bvh_node_pointer.h: the 32-bit node pointer and the node types it carries.
 *
 * Source: docs/instruction.md §4 (gpurt ShaderDefs.hlsli
 * "From the HW raytracing spec"; RADV pack_node_id / id_to_offset).
 *   node_type  = ptr[2:0]
 *   node_index = ptr >> 3, in units of 64 bytes; byte offset = (ptr & ~7) << 3
 */
#ifndef BVH_NODE_POINTER_H
#define BVH_NODE_POINTER_H

#include "bvh_platform.h"

#define BVH_NODE_TRIANGLE_0 0u /* types 0..3: triangle 0..3 of a triangle node */
#define BVH_NODE_TRIANGLE_3 3u
#define BVH_NODE_BOX16 4u
#define BVH_NODE_BOX32 5u
#define BVH_NODE_USER_0 6u /* instances in gpurt: the hardware returns all ones */
#define BVH_NODE_USER_1 7u /* procedural in gpurt: the hardware returns all ones */

/* "No child" (§4.1). gpurt also reserves 0xFFFFFFFE for the LDS stack's terminal marker. */
#define BVH_INVALID_NODE 0xffffffffu
#define BVH_TERMINAL_NODE 0xfffffffeu

#define BVH_NODE_ALIGNMENT 64u

BVH_FN bvh_u32 bvh_node_type(bvh_u32 node_pointer) {
    return node_pointer & 7u;
}

/* Index of the node's first 64-byte slot. */
BVH_FN bvh_u32 bvh_node_index(bvh_u32 node_pointer) {
    return node_pointer >> 3;
}

/* Byte offset of the node from the T# base: (ptr & ~7) << 3, as RADV's id_to_offset. */
BVH_FN bvh_u64 bvh_node_byte_offset(bvh_u32 node_pointer) {
    return ((bvh_u64)(node_pointer & ~7u)) << 3;
}

/* RADV's pack_node_id: the byte offset must be 64-byte aligned; offset >> 3 keeps the index. */
BVH_FN bvh_u32 bvh_make_node_pointer(bvh_u64 byte_offset, bvh_u32 type) {
    return (bvh_u32)(byte_offset >> 3) | (type & 7u);
}

BVH_FN bvh_i32 bvh_is_triangle_type(bvh_u32 type) {
    return type <= BVH_NODE_TRIANGLE_3;
}
BVH_FN bvh_i32 bvh_is_box_type(bvh_u32 type) {
    return type == BVH_NODE_BOX16 || type == BVH_NODE_BOX32;
}

/* Size of the node that a pointer of this type fetches, in 64-byte slots (§4.4). */
BVH_FN bvh_u32 bvh_node_slots(bvh_u32 type) {
    return type == BVH_NODE_BOX32 ? 2u : 1u;
}

#endif /* BVH_NODE_POINTER_H */
