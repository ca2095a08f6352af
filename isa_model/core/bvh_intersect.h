/*
 * bvh_intersect.h: image_bvh_intersect_ray and image_bvh_intersect_ray_lod as the backends run
 * them. The rules and their composition are bvh_intersect_reference.h; this dispatch takes the
 * same bounds check and triangle node, and tuned forms of the box node: box32 nodes in four
 * vector lanes (bvh_box32_path.h), box16 nodes four slots at a time (bvh_box_slots.h). Each
 * gives bvh_intersect_reference's bits on every output word, which tests/isa_model checks
 * against bvh_intersect_reference on random and adversarial nodes and on the instruction
 * corpus that the opencl backend runs too.
 */
#ifndef BVH_INTERSECT_H
#define BVH_INTERSECT_H

#include "bvh_box32_path.h"
#include "bvh_box_slots.h"
#include "bvh_intersect_reference.h"

/* The instruction (bvh_intersect_reference, with the box paths above). */
BVH_FN void bvh_intersect(const BvhNodeMemory* memory, const BvhDescriptor* desc,
                          bvh_u32 node_pointer, const BvhRay* ray, const BvhLodOperands* lod,
                          bvh_i32 lod_enabled, bvh_u32 options, bvh_u32 result[4],
                          bvh_u32 approx[4]) {
    bvh_u32 type = bvh_node_type(node_pointer);
    if (!bvh_node_in_bounds(memory, desc, node_pointer) || type >= BVH_NODE_USER_0) {
        bvh_fill_result(result, approx, BVH_INVALID_NODE);
    } else if (type == BVH_NODE_BOX32) {
        bvh_intersect_box32(memory, desc, node_pointer, ray, lod, lod_enabled, result, approx);
    } else if (bvh_is_box_type(type)) {
        bvh_intersect_box(memory, desc, node_pointer, ray, lod, lod_enabled, result, approx);
    } else {
        bvh_intersect_triangle(memory, desc, node_pointer, ray, options, result, approx);
    }
}

#endif /* BVH_INTERSECT_H */
