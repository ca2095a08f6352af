/*
 * bvh_traverse_reference.h: Listing 1 of Ikeda, Kulkarni and Harada (2022) -- the shader's
 * traversal loop around image_bvh_intersect_ray(_lod) -- in its reference form: one ray, one
 * node per step, the instruction's reference form (bvh_intersect_reference.h), every box
 * node's children pushed farthest first (docs/traversal.md §1). Written in the shared core's C
 * subset.
 *
 * The loop the backends run is bvh_traverse.h: the same step with the tuned instruction
 * (bvh_intersect) and a fast path for box nodes, and the rays-in-flight interleaving; both
 * share this file's types and the handling of each node's result, and the traversal tests
 * compare the two on hits, counters, streams and events.
 */
#ifndef BVH_TRAVERSE_REFERENCE_H
#define BVH_TRAVERSE_REFERENCE_H

#include "bvh_intersect_reference.h"

/* The private stack's capacity; a ray may be given a smaller limit (stack_limit). */
#define BVH_TRAVERSAL_STACK_CAPACITY 64u

#define BVH_RAY_ANY_HIT 1u /* stop at the first hit (occlusion, AO) */
#define BVH_RAY_LOD 2u     /* issue image_bvh_intersect_ray_lod with the ray's cone */
/* Bits 12..8: the LOD acceptance policy word (BVH_LOD_POLICY_*, bvh_lod_policy_reference.h);
 * 0, as in every ray written before policies existed, is the paper's rule. */
#define BVH_RAY_POLICY_SHIFT 8u

#define BVH_HIT_NONE 0u
#define BVH_HIT_TRIANGLE 1u
#define BVH_HIT_PROXY 2u

/* One query. Hits are accepted for t in (0, extent). 48 bytes, no padding on any device. */
typedef struct BvhTraversalRay {
    bvh_f32 origin[3];
    bvh_f32 dir[3];
    bvh_f32 extent;
    bvh_f32 lod_tan;    /* tan of the cone's half-angle (lod_tan operand) */
    bvh_f32 lod_width;  /* the cone's radius at the origin (lod_width operand) */
    bvh_u32 flags;      /* BVH_RAY_ANY_HIT | BVH_RAY_LOD | policy word << BVH_RAY_POLICY_SHIFT */
    bvh_u32 lod_random; /* the ray's random value (approxParams; docs/lod_policies.md) */
    bvh_f32 lod_param;  /* the acceptance policy's parameter (approxParams) */
} BvhTraversalRay;

/* The nearest hit. 32 bytes. */
typedef struct BvhTraversalHit {
    bvh_f32 t;         /* +inf: no hit */
    bvh_u32 kind;      /* BVH_HIT_NONE, BVH_HIT_TRIANGLE, BVH_HIT_PROXY */
    bvh_u32 primitive; /* triangle: its BVH-order index (word 12 + type of its node); proxy: 0 */
    bvh_u32 node;      /* node pointer: the triangle node, or the proxy's child pointer */
    bvh_f32 u, v;      /* triangle: barycentrics of vertices b and c; proxy: 0 */
    bvh_u32 face;      /* triangle: 1 front face (t_den >= 0), 0 back; proxy: entry axis 0..2 */
    bvh_u32 reserved;
} BvhTraversalHit;

/* Per-ray work (docs/traversal.md §1). 32 bytes. */
typedef struct BvhRayCounters {
    bvh_u32 box_fetches;     /* box node instructions issued */
    bvh_u32 tri_fetches;     /* triangle node instructions issued */
    bvh_u32 proxies;         /* accepted children reported by the extension */
    bvh_u32 iterations;      /* stream length: instructions issued, plus coverage_reads */
    bvh_u32 stack_peak;      /* deepest stack use */
    bvh_u32 stack_overflows; /* children dropped because the stack was full */
    bvh_u32 proxy_passes;    /* coverage, miss=pass: accepted children drawn out and passed by */
    bvh_u32 coverage_reads;  /* coverage: box nodes whose coverage entry was read (stream
                                entries of type 7, counted in iterations too) */
} BvhRayCounters;

BVH_STATIC_ASSERT(sizeof(BvhTraversalRay) == 48, traversal_ray_is_48_bytes);
BVH_STATIC_ASSERT(sizeof(BvhTraversalHit) == 32, traversal_hit_is_32_bytes);
BVH_STATIC_ASSERT(sizeof(BvhRayCounters) == 32, ray_counters_are_32_bytes);

/* The instruction's ray operands: inv_dir = 1 / dir, as gpurt and RADV compute it
 * (docs/instruction.md §2); the division is correctly rounded on both backends. */
BVH_FN BvhRay bvh_traversal_operands(const BvhTraversalRay* query) {
    BvhRay ray;
    bvh_u32 a;
    for (a = 0u; a < 3u; ++a) {
        ray.origin[a] = query->origin[a];
        ray.dir[a] = query->dir[a];
        ray.inv_dir[a] = 1.0f / query->dir[a];
    }
    ray.extent = query->extent;
    return ray;
}

/* A triangle node's result (return mode 1): accept t = t_num / t_den in (0, extent). */
BVH_FN bvh_i32 bvh_take_triangle_hit(const BvhNodeMemory* memory, bvh_u32 node,
                                     const bvh_u32 result[4], BvhRay* ray, BvhTraversalHit* hit) {
    bvh_f32 t_den = bvh_as_f32(result[1]);
    bvh_f32 t = bvh_as_f32(result[0]) / t_den;
    if (!(t > 0.0f && t < ray->extent)) return 0;
    ray->extent = t;
    hit->t = t;
    hit->kind = BVH_HIT_TRIANGLE;
    hit->node = node;
    hit->primitive = bvh_load_u32(memory->words, bvh_triangle_primitive_word(node));
    hit->u = bvh_as_f32(result[2]) / t_den;
    hit->v = bvh_as_f32(result[3]) / t_den;
    hit->face = (result[1] >> 31) == 0u ? 1u : 0u;
    return 1;
}

/*
 * The proxy distance guard: decode(dist29) is never behind the box's computed entry t0, but
 * t0 (slab arithmetic: a subtraction and a product with the rounded 1/dir) and a triangle's
 * t_num / t_den (dot products, a division) round differently, so a triangle lying on the
 * box's entry face (a wall, a floor) can compute a t a few ulp below t0. The shader
 * therefore pulls the proxy distance in by 2^-20 relative (8 to 16 ulp), as box_grow widens
 * the far side of the box test; the traversal tests check no proxy is then behind the
 * nearest hit the exact instruction finds among the proxy's own triangles.
 */
#define BVH_PROXY_DISTANCE_GUARD (1.0f - 0x1p-20f)

/* updateMinHit of Listing 1 for an accepted child: its box is the hit, at the guarded
 * dist29 distance, through the face of its entry axis. */
BVH_FN bvh_i32 bvh_take_proxy_hit(bvh_u32 child, bvh_u32 approx, BvhRay* ray,
                                  BvhTraversalHit* hit) {
    bvh_f32 t = bvh_approx_distance(approx) * BVH_PROXY_DISTANCE_GUARD;
    if (!(t < ray->extent)) return 0;
    ray->extent = t;
    hit->t = t;
    hit->kind = BVH_HIT_PROXY;
    hit->node = child;
    hit->primitive = 0u;
    hit->u = 0.0f;
    hit->v = 0.0f;
    hit->face = bvh_approx_axis(approx);
    return 1;
}

BVH_FN void bvh_clear_traversal(BvhTraversalHit* hit, BvhRayCounters* counters) {
    hit->t = bvh_pos_inf();
    hit->kind = BVH_HIT_NONE;
    hit->primitive = 0u;
    hit->node = BVH_INVALID_NODE;
    hit->u = 0.0f;
    hit->v = 0.0f;
    hit->face = 0u;
    hit->reserved = 0u;
    counters->box_fetches = 0u;
    counters->tri_fetches = 0u;
    counters->proxies = 0u;
    counters->iterations = 0u;
    counters->stack_peak = 0u;
    counters->stack_overflows = 0u;
    counters->proxy_passes = 0u;
    counters->coverage_reads = 0u;
}

/* Makes room on a full stack by dropping its bottom entry (pushed first: the farthest). */
BVH_FN void bvh_stack_drop_oldest(bvh_u32* stack, bvh_u32* depth, BvhRayCounters* counters) {
    bvh_u32 i;
    counters->stack_overflows += 1u;
    if (*depth == 0u) return;
    for (i = 1u; i < *depth; ++i) stack[i - 1u] = stack[i];
    *depth -= 1u;
}

/*
 * What an observer of one ray needs besides its instruction stream (docs/traversal.md §1): for
 * the k-th box node issued, its four result words (the hit children, nearest first, or
 * BVH_INVALID_NODE), every accepted child in the order the loop took it, and every child the
 * coverage proxy passed by (docs/lod_policies.md §6) in the same way. A full buffer stops
 * recording, never the traversal: box_fetches, proxies and proxy_passes say how many were due.
 * The visits report reads these; the kernel, the timing model and the trace writer pass none.
 */
typedef struct BvhTraversalEvents {
    bvh_u32* box_results;        /* 4 words per box node issued */
    bvh_u32 box_result_capacity; /* in box nodes */
    bvh_u32* accepted;           /* accepted children's pointers */
    bvh_u32 accepted_capacity;
    bvh_u32* passed; /* passed-by children's pointers (0: not recorded) */
    bvh_u32 passed_capacity;
} BvhTraversalEvents;

BVH_FN void bvh_record_box_results(BvhTraversalEvents* events, bvh_u32 box_index,
                                   const bvh_u32 result[4]) {
    bvh_u32 i;
    if (box_index >= events->box_result_capacity) return;
    for (i = 0u; i < 4u; ++i) events->box_results[4u * box_index + i] = result[i];
}

/*
 * One ray's place in Listing 1: the node it issues next (BVH_INVALID_NODE when it is done),
 * its private stack and its operands. A backend may keep several rays' states and step them
 * in turn (docs/traversal.md §1): each ray performs the same operations in the same order
 * whichever rays share the thread, so the bits do not depend on the interleaving.
 */
typedef struct BvhTraversalState {
    bvh_u32 stack[BVH_TRAVERSAL_STACK_CAPACITY];
    bvh_u32 depth;
    bvh_u32 node;
    bvh_u32 stack_limit;
    bvh_i32 lod_enabled;
    bvh_i32 any_hit;
    BvhRay ray;
    BvhLodOperands lod;
} BvhTraversalState;

BVH_FN void bvh_traversal_begin(BvhTraversalState* state, bvh_u32 root,
                                const BvhTraversalRay* query, bvh_u32 stack_limit,
                                BvhTraversalHit* hit, BvhRayCounters* counters) {
    state->depth = 0u;
    state->node = root;
    state->stack_limit =
        stack_limit > BVH_TRAVERSAL_STACK_CAPACITY ? BVH_TRAVERSAL_STACK_CAPACITY : stack_limit;
    state->lod_enabled = (query->flags & BVH_RAY_LOD) != 0u;
    state->any_hit = (query->flags & BVH_RAY_ANY_HIT) != 0u;
    state->ray = bvh_traversal_operands(query);
    state->lod.tan_half_angle = query->lod_tan;
    state->lod.width = query->lod_width;
    state->lod.policy = (query->flags >> BVH_RAY_POLICY_SHIFT) & BVH_LOD_POLICY_WORD_MASK;
    state->lod.param = query->lod_param;
    state->lod.random = query->lod_random;
    bvh_clear_traversal(hit, counters);
}

/* Starts the step: the node's pointer into the stream (when there is room) and one more
 * iteration. */
BVH_FN void bvh_traversal_issue(bvh_u32 node, BVH_GLOBAL bvh_u32* stream, bvh_u32 stream_capacity,
                                BvhRayCounters* counters) {
    if (counters->iterations < stream_capacity) stream[counters->iterations] = node;
    counters->iterations += 1u;
}

/* A triangle node's result: keep the hit when it is nearer; returns whether the ray is done
 * (an any-hit ray that hit). */
BVH_FN bvh_i32 bvh_traversal_take_triangle(const BvhNodeMemory* memory, bvh_u32 node,
                                           const bvh_u32 result[4], BvhTraversalState* state,
                                           BvhTraversalHit* hit, BvhRayCounters* counters) {
    counters->tri_fetches += 1u;
    return bvh_take_triangle_hit(memory, node, result, &state->ray, hit) && state->any_hit;
}

/* A box node issued: its results recorded (when observed) and counted. */
BVH_FN void bvh_traversal_count_box(BvhTraversalEvents* events, const bvh_u32 result[4],
                                    BvhRayCounters* counters) {
    if (events) bvh_record_box_results(events, counters->box_fetches, result);
    counters->box_fetches += 1u;
}

/*
 * A box node's children (Listing 1): the hit children, farthest first, are pushed, so the
 * nearest is visited next; an accepted child is a hit in its own right (updateMinHit) and is
 * not pushed. Any-hit rays stop at the first hit. A push onto a full stack drops the oldest
 * entry (the farthest pending subtree) and counts it, so an overflow is never silent. Returns
 * whether the ray is done.
 */
BVH_FN bvh_i32 bvh_traversal_visit_children(BvhTraversalState* state, const bvh_u32 result[4],
                                            const bvh_u32 approx[4], BvhTraversalEvents* events,
                                            BvhTraversalHit* hit, BvhRayCounters* counters) {
    bvh_i32 slot, done = 0;
    for (slot = 3; slot >= 0 && !done; --slot) {
        if (result[slot] == BVH_INVALID_NODE) continue;
        if (bvh_approx_passed(approx[slot])) {
            if (events && counters->proxy_passes < events->passed_capacity)
                events->passed[counters->proxy_passes] = result[slot];
            counters->proxy_passes += 1u; /* the coverage proxy drawn out: passed by */
        } else if (bvh_approx_accepted(approx[slot])) {
            if (events && counters->proxies < events->accepted_capacity)
                events->accepted[counters->proxies] = result[slot];
            counters->proxies += 1u;
            done =
                bvh_take_proxy_hit(result[slot], approx[slot], &state->ray, hit) && state->any_hit;
        } else {
            if (state->depth == state->stack_limit)
                bvh_stack_drop_oldest(state->stack, &state->depth, counters);
            if (state->depth < state->stack_limit) state->stack[state->depth++] = result[slot];
            if (state->depth > counters->stack_peak) counters->stack_peak = state->depth;
        }
    }
    return done;
}

/* Ends the step: pop the next node, or none when the ray is done or the stack is empty. */
BVH_FN void bvh_traversal_pop(BvhTraversalState* state, bvh_i32 done) {
    state->node = !done && state->depth > 0u ? state->stack[--state->depth] : BVH_INVALID_NODE;
}

/* Ends a triangle node's step: after triangle 1 of a paired node (a type 1 pointer, the one its
 * parent holds) the loop tests the node's triangle 0 before it pops, unless the ray is done
 * (gpurt TraceRay1_1.hlsl; bvh_layout.h bvh_is_pair_pointer). */
BVH_FN void bvh_traversal_after_triangle(BvhTraversalState* state, bvh_u32 node, bvh_i32 done) {
    if (!done && bvh_is_pair_pointer(node)) {
        state->node = bvh_pair_triangle_0(node);
        return;
    }
    bvh_traversal_pop(state, done);
}

/*
 * The coverage proxy's read (docs/lod_policies.md §6): when the instruction drew a child of this
 * box node against its coverage, it read the child's coverage entry; the stream gets that read
 * as an entry of type 7 (memory only, as a proxy's range read: timing::kRangeReadType) at the
 * entry's 64-byte slot, the table placed after the node memory's last byte. One read per box
 * node: the first drawn child's entry (siblings' entries are adjacent, as the children are).
 */
#define BVH_MEMORY_READ_TYPE 7u
BVH_FN void bvh_traversal_coverage_read(const BvhNodeMemory* memory, const BvhTraversalState* state,
                                        const bvh_u32 result[4], const bvh_u32 approx[4],
                                        BVH_GLOBAL bvh_u32* stream, bvh_u32 stream_capacity,
                                        BvhRayCounters* counters) {
    bvh_u32 i;
    if (!state->lod_enabled ||
        (state->lod.policy & BVH_LOD_POLICY_ID_MASK) != BVH_LOD_POLICY_COVERAGE)
        return;
    for (i = 0u; i < 4u; ++i) {
        if (result[i] != BVH_INVALID_NODE && bvh_approx_coverage_drawn(approx[i])) {
            bvh_u64 byte = 4u * memory->word_count + 4u * bvh_coverage_entry_word(result[i]);
            bvh_traversal_issue(bvh_make_node_pointer(byte & ~(bvh_u64)63u, BVH_MEMORY_READ_TYPE),
                                stream, stream_capacity, counters);
            counters->coverage_reads += 1u;
            return;
        }
    }
}

/*
 * One iteration of Listing 1. Issue the instruction on the state's node with the current hit
 * distance as ray_extent; a triangle node may shorten the ray (and a pair's triangle 1 leads to
 * its triangle 0); a box node's children are visited nearest first. Then pop the next node. With
 * stream_capacity > 0 the node pointers are written in issue order into stream[0 ..
 * stream_capacity); with events (0 when unobserved) the box results and accepted children are
 * recorded too.
 */
BVH_FN void bvh_traversal_step_reference(const BvhNodeMemory* memory, const BvhDescriptor* desc,
                                         bvh_u32 options, BvhTraversalState* state,
                                         BVH_GLOBAL bvh_u32* stream, bvh_u32 stream_capacity,
                                         BvhTraversalEvents* events, BvhTraversalHit* hit,
                                         BvhRayCounters* counters) {
    bvh_u32 result[4], approx[4];
    bvh_u32 node = state->node;
    bvh_u32 type = bvh_node_type(node);
    bvh_i32 done = 0;
    bvh_traversal_issue(node, stream, stream_capacity, counters);
    bvh_intersect_reference(memory, desc, node, &state->ray, &state->lod, state->lod_enabled,
                            options, result, approx);
    if (bvh_is_triangle_type(type)) {
        done = bvh_traversal_take_triangle(memory, node, result, state, hit, counters);
        bvh_traversal_after_triangle(state, node, done);
        return;
    }
    if (bvh_is_box_type(type)) {
        bvh_traversal_count_box(events, result, counters);
        bvh_traversal_coverage_read(memory, state, result, approx, stream, stream_capacity,
                                    counters);
        done = bvh_traversal_visit_children(state, result, approx, events, hit, counters);
    }
    bvh_traversal_pop(state, done);
}

/* Listing 1 for one ray, from the root until no node is left or an any-hit ray hits. */
BVH_FN void bvh_traverse_reference(const BvhNodeMemory* memory, const BvhDescriptor* desc,
                                   bvh_u32 root, const BvhTraversalRay* query, bvh_u32 options,
                                   bvh_u32 stack_limit, BVH_GLOBAL bvh_u32* stream,
                                   bvh_u32 stream_capacity, BvhTraversalEvents* events,
                                   BvhTraversalHit* hit, BvhRayCounters* counters) {
    BvhTraversalState state;
    bvh_traversal_begin(&state, root, query, stack_limit, hit, counters);
    while (state.node != BVH_INVALID_NODE)
        bvh_traversal_step_reference(memory, desc, options, &state, stream, stream_capacity, events,
                                     hit, counters);
}

#endif /* BVH_TRAVERSE_REFERENCE_H */
