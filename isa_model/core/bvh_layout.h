/*
 * bvh_layout.h: the node memory image, byte for byte. The one definition of every node
 * layout: the encoder, the instruction model, the traversal and the kernels include it.
 *
 * All nodes are little-endian, 64-byte aligned, and read as 32-bit words. The instruction
 * reads node memory through bvh_load_* (below) and the word offsets defined here; the structs
 * exist so that host code can build nodes field by field and so that the offsets are checked
 * at compile time on both sides (BVH_STATIC_ASSERT works in OpenCL C 1.2 too).
 */
#ifndef BVH_LAYOUT_H
#define BVH_LAYOUT_H

#include "bvh_node_pointer.h"

/*
 * box32, 128 bytes, type 5. Source: docs/instruction.md §5 (gpurt
 * BoxNode1_0.hlsli; RADV radv_bvh_box32_node). Bytes 112..127 are not read by RDNA2; the LOD
 * extension keeps its per-node fields there (docs/instruction.md §14), so it costs no memory.
 */
typedef struct BvhBox32Node {
    bvh_u32 child[4];       /* 0..15: child node pointers, 0xFFFFFFFF = empty slot */
    bvh_f32 bounds[4][6];   /* 16 + 24 i: child i min.xyz then max.xyz */
    bvh_u32 first_triangle; /* 112: first triangle (BVH order) of this node's subtree */
    bvh_u32 triangle_count; /* 116: number of triangles in this node's subtree */
    bvh_u32 emissive_mask;  /* 120 (low byte): bit i = child i's subtree holds an emitter */
    bvh_u32 reserved;       /* 124 */
} BvhBox32Node;

BVH_STATIC_ASSERT(sizeof(BvhBox32Node) == 128, box32_is_128_bytes);
BVH_STATIC_ASSERT(BVH_OFFSETOF(BvhBox32Node, bounds) == 16, box32_bounds_at_16);
BVH_STATIC_ASSERT(BVH_OFFSETOF(BvhBox32Node, first_triangle) == 112, box32_first_at_112);
BVH_STATIC_ASSERT(BVH_OFFSETOF(BvhBox32Node, triangle_count) == 116, box32_count_at_116);
BVH_STATIC_ASSERT(BVH_OFFSETOF(BvhBox32Node, emissive_mask) == 120, box32_mask_at_120);

#define BVH_BOX32_WORDS 32u
#define BVH_BOX32_CHILD_WORD 0u
#define BVH_BOX32_BOUNDS_WORD 4u /* child i: words 4 + 6 i .. 9 + 6 i */
#define BVH_BOX32_FIRST_TRIANGLE_WORD 28u
#define BVH_BOX32_TRIANGLE_COUNT_WORD 29u
#define BVH_BOX32_EMISSIVE_MASK_WORD 30u

/*
 * box16, 64 bytes, type 4. Source: §5.2 (gpurt BoxNode1_0.hlsli; RADV radv_bvh_box16_node).
 * Child i's box is six binary16 values at byte 16 + 12 i: dword0 = min.x | min.y << 16,
 * dword1 = min.z | max.x << 16, dword2 = max.y | max.z << 16. Builders round min toward -inf
 * and max toward +inf; widening to fp32 is exact. There is no room for the LOD fields: a box16
 * node's subtree holds no emitter (the encoder keeps such nodes box32, so its emissive mask is
 * 0 by construction) and its triangle range is a range record (below).
 */
typedef struct BvhBox16Node {
    bvh_u32 child[4];
    bvh_u32 bounds[4][3];
} BvhBox16Node;

BVH_STATIC_ASSERT(sizeof(BvhBox16Node) == 64, box16_is_64_bytes);
BVH_STATIC_ASSERT(BVH_OFFSETOF(BvhBox16Node, bounds) == 16, box16_bounds_at_16);

#define BVH_BOX16_WORDS 16u
#define BVH_BOX16_BOUNDS_WORD 4u /* child i: words 4 + 3 i .. 6 + 3 i */

/*
 * Triangle node, 64 bytes, types 0..3. Source: §5.3 (RRA triangle_node.cpp; gpurt
 * TriangleNode1_0.hlsli). Five vertex slots V0..V4 at 12 k, the triangle ID dword at 60
 * (byte t = ID byte of triangle type t: I_SRC in bits 1:0, J_SRC in bits 3:2). The RADV format
 * stores one triangle per node (type 0: V0, V1, V2) and its primitive index at byte 48 (the V4
 * slot, which type 0 does not read), as RADV does. A paired node (gpurt's pair compression)
 * adds a second triangle as type 1 (V1, V3, V2) with its primitive index at byte 52: the
 * primitive index of type t is word 12 + t. (gpurt keeps primIndex0/1 at 52/56 and a geometry
 * index at 48; bvhsim has one geometry and keeps RADV's byte 48 for type 0.)
 */
typedef struct BvhTriangleNode {
    bvh_f32 v[5][3];     /* 0..59 */
    bvh_u32 triangle_id; /* 60 */
} BvhTriangleNode;

BVH_STATIC_ASSERT(sizeof(BvhTriangleNode) == 64, triangle_is_64_bytes);
BVH_STATIC_ASSERT(BVH_OFFSETOF(BvhTriangleNode, triangle_id) == 60, triangle_id_at_60);

#define BVH_TRIANGLE_WORDS 16u
#define BVH_TRIANGLE_PRIMITIVE_WORD 12u /* byte 48: type 0; type t at word 12 + t */
#define BVH_TRIANGLE_ID_WORD 15u        /* byte 60 */
/* The identity swizzle (I_SRC = 1, J_SRC = 2) that RADV writes for every triangle. */
#define BVH_TRIANGLE_ID_IDENTITY 9u

/*
 * Vertex slots of triangle types 0..3 in hardware order (a, b, c), packed 4 bits each:
 * RRA's table {0x210, 0x231, 0x432, 0x042} (§5.3). a = bits 3:0, b = 7:4, c = 11:8.
 */
BVH_FN bvh_u32 bvh_triangle_vertex_slot(bvh_u32 type, bvh_u32 vertex) {
    bvh_u32 table = type == 0u ? 0x210u : type == 1u ? 0x231u : type == 2u ? 0x432u : 0x042u;
    return (table >> (4u * vertex)) & 0xfu;
}

/*
 * A paired node is referenced by its triangle 1 alone, one child slot for both triangles (gpurt
 * BuildQBVH.hlsl: "Pair compressed triangles nodes are referenced by triangle 1"); the shader
 * tests triangle 1, then triangle 0 of the same node (gpurt TraceRay1_1.hlsl, "Intersect with
 * triangle 0 next": the pointer with its type cleared). RADV's images hold no type 1 pointer.
 */
BVH_FN bvh_i32 bvh_is_pair_pointer(bvh_u32 node_pointer) {
    return bvh_node_type(node_pointer) == BVH_NODE_TRIANGLE_0 + 1u;
}
BVH_FN bvh_u32 bvh_pair_triangle_0(bvh_u32 node_pointer) {
    return node_pointer & ~7u;
}

/* The word of node memory that holds the primitive index of a triangle pointer's triangle. */
BVH_FN bvh_u64 bvh_triangle_primitive_word(bvh_u32 node_pointer) {
    return bvh_node_byte_offset(node_pointer) / 4u + BVH_TRIANGLE_PRIMITIVE_WORD +
           bvh_node_type(node_pointer);
}

/*
 * Range records (docs/bvh_formats.md): the triangle range {first, count} of a box16 node, which
 * box32 keeps at bytes 112..119, in a table of 8 bytes per 64-byte node slot after the nodes,
 * as RADV keeps a parent link per 64 B of nodes beside them: the record of the node at slot k
 * is at table byte 8 k, so a shader finds it from the pointer alone. Records of other slots
 * are 0.
 */
#define BVH_RANGE_RECORD_WORDS 2u
BVH_FN bvh_u64 bvh_range_record_word(bvh_u64 table_word, bvh_u32 node_pointer) {
    return table_word + (bvh_u64)BVH_RANGE_RECORD_WORDS * bvh_node_index(node_pointer);
}

/*
 * Coverage table (docs/bvh_formats.md "Coverage table"): for the coverage-aware LOD proxy
 * (docs/lod_policies.md §6), the fraction of each face of a child's box that its subtree's
 * triangles cover, one byte per axis (0..255 = 0..1): byte a of the entry word = axis a's face
 * (the box projected along a), bits 31..24 zero. Two words per 64-byte node slot, parallel to
 * the range records: the entry of the node at slot k is word 2 k, except that a paired
 * triangle node, named by its type 1 pointer (both triangles), has word 2 k + 1. It lies
 * beside the node image, not in it (the image's bytes and fingerprint are unchanged); the
 * timing model places it after the image's last byte.
 */
#define BVH_COVERAGE_WORDS_PER_SLOT 2u
#define BVH_COVERAGE_FULL 255u
BVH_FN bvh_u64 bvh_coverage_entry_word(bvh_u32 node_pointer) {
    return (bvh_u64)BVH_COVERAGE_WORDS_PER_SLOT * bvh_node_index(node_pointer) +
           (bvh_is_pair_pointer(node_pointer) ? 1u : 0u);
}

/* The node memory an instruction reads: word 0 = the byte at T#.base_address * 256; and the
 * coverage table beside it (coverage_word_count = 0: none, every coverage reads as full). */
typedef struct BvhNodeMemory {
    BVH_GLOBAL const bvh_u32* words;
    bvh_u64 word_count;
    BVH_GLOBAL const bvh_u32* coverage;
    bvh_u64 coverage_word_count;
} BvhNodeMemory;

/* Node memory is an array of 32-bit words; `word` counts from the T# base. */
BVH_FN bvh_u32 bvh_load_u32(BVH_GLOBAL const bvh_u32* memory, bvh_u64 word) {
    return memory[word];
}
BVH_FN bvh_f32 bvh_load_f32(BVH_GLOBAL const bvh_u32* memory, bvh_u64 word) {
    return bvh_as_f32(memory[word]);
}

#endif /* BVH_LAYOUT_H */
