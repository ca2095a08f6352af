/*
 * bvh_traverse.h: Listing 1 of Ikeda, Kulkarni and Harada (2022) as the backends run it,
 * written once in the shared core's C subset and compiled by both backends
 * (kernels/traverse.cl and traversal/src/cpu_backend.cpp), so hits, counters and instruction
 * streams are identical bit for bit (docs/traversal.md §1). The loop's reference form, its
 * types and the handling of each node's result are bvh_traverse_reference.h; this file adds
 * the tuned instruction (bvh_intersect), the box nodes' fast path and the rays in flight, none
 * of which changes a bit of the reference's hits, counters, streams or events.
 */
#ifndef BVH_TRAVERSE_H
#define BVH_TRAVERSE_H

#include "bvh_intersect.h"
#include "bvh_traverse_reference.h"

/* Whether the extension accepted any of a box node's four children. */
BVH_FN bvh_i32 bvh_any_accepted(const bvh_u32 approx[4]) {
    return bvh_approx_accepted(approx[0]) || bvh_approx_accepted(approx[1]) ||
           bvh_approx_accepted(approx[2]) || bvh_approx_accepted(approx[3]);
}

/*
 * The loop's pushes and pop after a box node of the baseline instruction, when the stack has
 * room for all four children: the same stack, peak and next node as pushing the hit children
 * farthest first and popping the nearest, but the nearest is taken without passing through the
 * stack. Each choice is a branch on a result word, so a CPU predicts the next node and starts
 * its fetch before the box test that decides it is done (docs/traversal.md §1). The caller
 * takes this path only when no child is accepted (always so without the extension) and no push
 * can overflow.
 */
BVH_FN void bvh_traversal_take_children(BvhTraversalState* state, const bvh_u32 result[4],
                                        BvhRayCounters* counters) {
    bvh_u32 depth = state->depth;
    if (result[3] != BVH_INVALID_NODE) state->stack[depth++] = result[3];
    if (result[2] != BVH_INVALID_NODE) state->stack[depth++] = result[2];
    if (result[1] != BVH_INVALID_NODE) state->stack[depth++] = result[1];
    if (result[0] != BVH_INVALID_NODE) {
        if (depth + 1u > counters->stack_peak) counters->stack_peak = depth + 1u;
        state->node = result[0];
    } else {
        if (depth > counters->stack_peak) counters->stack_peak = depth;
        state->node = depth > 0u ? state->stack[--depth] : BVH_INVALID_NODE;
    }
    state->depth = depth;
}

/*
 * bvh_traversal_step_reference with the tuned instruction, and with the fast path above
 * whenever no child is accepted and four pushes fit on the stack.
 */
BVH_FN_LOOP_BODY void bvh_traversal_step(const BvhNodeMemory* memory, const BvhDescriptor* desc,
                                         bvh_u32 options, BvhTraversalState* state,
                                         BVH_GLOBAL bvh_u32* stream, bvh_u32 stream_capacity,
                                         BvhTraversalEvents* events, BvhTraversalHit* hit,
                                         BvhRayCounters* counters) {
    bvh_u32 result[4], approx[4];
    bvh_u32 node = state->node;
    bvh_u32 type = bvh_node_type(node);
    bvh_i32 done = 0;
    bvh_traversal_issue(node, stream, stream_capacity, counters);
    bvh_intersect(memory, desc, node, &state->ray, &state->lod, state->lod_enabled, options, result,
                  approx);
    if (bvh_is_triangle_type(type)) {
        done = bvh_traversal_take_triangle(memory, node, result, state, hit, counters);
        bvh_traversal_after_triangle(state, node, done);
        return;
    }
    if (bvh_is_box_type(type)) {
        bvh_traversal_count_box(events, result, counters);
        bvh_traversal_coverage_read(memory, state, result, approx, stream, stream_capacity,
                                    counters);
        if (state->depth + 4u <= state->stack_limit &&
            !(state->lod_enabled && bvh_any_accepted(approx))) {
            bvh_traversal_take_children(state, result, counters);
            return;
        }
        done = bvh_traversal_visit_children(state, result, approx, events, hit, counters);
    }
    bvh_traversal_pop(state, done);
}

/* Listing 1 for one ray, from the root until no node is left or an any-hit ray hits
 * (bvh_traverse_reference, as the backends run it). */
BVH_FN void bvh_traverse_observed(const BvhNodeMemory* memory, const BvhDescriptor* desc,
                                  bvh_u32 root, const BvhTraversalRay* query, bvh_u32 options,
                                  bvh_u32 stack_limit, BVH_GLOBAL bvh_u32* stream,
                                  bvh_u32 stream_capacity, BvhTraversalEvents* events,
                                  BvhTraversalHit* hit, BvhRayCounters* counters) {
    BvhTraversalState state;
    bvh_traversal_begin(&state, root, query, stack_limit, hit, counters);
    while (state.node != BVH_INVALID_NODE)
        bvh_traversal_step(memory, desc, options, &state, stream, stream_capacity, events, hit,
                           counters);
}

/* Listing 1 unobserved: what the backends, the trace writer and the timing model run. */
BVH_FN void bvh_traverse(const BvhNodeMemory* memory, const BvhDescriptor* desc, bvh_u32 root,
                         const BvhTraversalRay* query, bvh_u32 options, bvh_u32 stack_limit,
                         BVH_GLOBAL bvh_u32* stream, bvh_u32 stream_capacity, BvhTraversalHit* hit,
                         BvhRayCounters* counters) {
    bvh_traverse_observed(memory, desc, root, query, options, stack_limit, stream, stream_capacity,
                          (BvhTraversalEvents*)0, hit, counters);
}

#define BVH_RAYS_IN_FLIGHT 8u

/*
 * Listing 1 for rays[0 .. count) with BVH_RAYS_IN_FLIGHT of them in flight: each ray's state is
 * stepped in turn and the node it issues next prefetched, so one ray's node fetch overlaps the
 * other rays' work where a ray alone would wait for every node of its path in turn
 * (docs/traversal.md §1, "Rays in flight"). Each ray performs the steps it performs alone, so
 * its hit and counters, stored when it finishes, are its own bits. No streams.
 */
BVH_FN void bvh_traverse_in_flight(const BvhNodeMemory* memory, const BvhDescriptor* desc,
                                   bvh_u32 root, BVH_GLOBAL const BvhTraversalRay* rays,
                                   bvh_u64 count, bvh_u32 options, bvh_u32 stack_limit,
                                   BVH_GLOBAL BvhTraversalHit* hits,
                                   BVH_GLOBAL BvhRayCounters* counters) {
    BvhTraversalState state[BVH_RAYS_IN_FLIGHT];
    BvhTraversalHit hit[BVH_RAYS_IN_FLIGHT];
    BvhRayCounters counter[BVH_RAYS_IN_FLIGHT];
    bvh_u64 ray_of[BVH_RAYS_IN_FLIGHT];
    bvh_u64 next = 0u;
    bvh_u32 lane, busy = BVH_RAYS_IN_FLIGHT;
    for (lane = 0u; lane < BVH_RAYS_IN_FLIGHT; ++lane) state[lane].node = BVH_INVALID_NODE;
    while (busy > 0u) {
        busy = 0u;
        for (lane = 0u; lane < BVH_RAYS_IN_FLIGHT; ++lane) {
            if (state[lane].node != BVH_INVALID_NODE) {
                bvh_traversal_step(memory, desc, options, &state[lane], (BVH_GLOBAL bvh_u32*)0, 0u,
                                   (BvhTraversalEvents*)0, &hit[lane], &counter[lane]);
                if (state[lane].node == BVH_INVALID_NODE) {
                    hits[ray_of[lane]] = hit[lane];
                    counters[ray_of[lane]] = counter[lane];
                }
            }
            if (state[lane].node == BVH_INVALID_NODE && next < count) {
                BvhTraversalRay query = rays[next];
                ray_of[lane] = next++;
                bvh_traversal_begin(&state[lane], root, &query, stack_limit, &hit[lane],
                                    &counter[lane]);
            }
            if (state[lane].node != BVH_INVALID_NODE) {
                BVH_GLOBAL const bvh_u32* words =
                    memory->words + bvh_node_byte_offset(state[lane].node) / 4u;
                BVH_PREFETCH_LINE(words);
                BVH_PREFETCH_LINE(words + 16);
                ++busy;
            }
        }
    }
}

#endif /* BVH_TRAVERSE_H */
