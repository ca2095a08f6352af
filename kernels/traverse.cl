/*
 * traverse.cl: Listing 1 (traversal/core/bvh_traverse.h) on the node memory image, for the
 * rays [i * rays_per_item, (i + 1) * rays_per_item) of work item i. The same loop runs on the
 * cpu backend; the two agree bit for bit.
 *
 * One ray per item (rays_per_item = 1) suits a GPU. On a CPU device the host launches
 * work-groups of one item that each trace a run of rays: PoCL runs a work-group as a loop over
 * its items and gives every private array (the traversal stack, the node's words) one copy
 * per item, so a large group touches megabytes of stack where one item's copy stays in L1
 * (docs/traversal.md §1, "The opencl backend on a CPU device"). There, for a node image larger
 * than the device's cache, an item steps four rays in turn and prefetches each one's next node,
 * as the cpu backend does (docs/traversal.md §1, "Rays in flight").
 */
#pragma OPENCL FP_CONTRACT OFF
#include "bvh_traverse.h"

/* OpenCL's prefetch() is a hint that PoCL compiles to no instruction; Clang-based compilers
 * (PoCL among them) take Clang's own builtin, which emits the CPU's prefetch. */
#if defined(__clang__) && defined(__has_builtin)
#if __has_builtin(__builtin_prefetch)
#define PREFETCH_NODE(words) __builtin_prefetch(words)
#endif
#endif
#ifndef PREFETCH_NODE
#define PREFETCH_NODE(words) prefetch(words, 32)
#endif

#define RAYS_IN_FLIGHT 4u

/* The rays [first, end) with RAYS_IN_FLIGHT of them stepped in turn; each ray performs the
 * steps it performs alone, so hits and counters are the same bits. No streams. */
static void traverse_interleaved(const BvhNodeMemory* memory, const BvhDescriptor* desc,
                                 uint root, __global const BvhTraversalRay* rays, ulong first,
                                 ulong end, uint options, uint stack_limit,
                                 __global BvhTraversalHit* hits,
                                 __global BvhRayCounters* counters, __global uint* no_stream) {
    BvhTraversalState state[RAYS_IN_FLIGHT];
    BvhTraversalHit hit[RAYS_IN_FLIGHT];
    BvhRayCounters counter[RAYS_IN_FLIGHT];
    ulong ray_of[RAYS_IN_FLIGHT];
    ulong next = first;
    uint busy = RAYS_IN_FLIGHT;
    for (uint lane = 0; lane < RAYS_IN_FLIGHT; ++lane) state[lane].node = BVH_INVALID_NODE;
    while (busy > 0u) {
        busy = 0u;
        for (uint lane = 0; lane < RAYS_IN_FLIGHT; ++lane) {
            if (state[lane].node != BVH_INVALID_NODE) {
                bvh_traversal_step(memory, desc, options, &state[lane], no_stream, 0u,
                                   (BvhTraversalEvents*)0, &hit[lane], &counter[lane]);
                if (state[lane].node == BVH_INVALID_NODE) {
                    hits[ray_of[lane]] = hit[lane];
                    counters[ray_of[lane]] = counter[lane];
                }
            }
            if (state[lane].node == BVH_INVALID_NODE && next < end) {
                BvhTraversalRay query = rays[next];
                ray_of[lane] = next++;
                bvh_traversal_begin(&state[lane], root, &query, stack_limit, &hit[lane],
                                    &counter[lane]);
            }
            if (state[lane].node != BVH_INVALID_NODE) {
                __global const uint* words =
                    memory->words + bvh_node_byte_offset(state[lane].node) / 4u;
                PREFETCH_NODE(words);
                PREFETCH_NODE(words + 16);
                ++busy;
            }
        }
    }
}

__kernel void traverse(__global const uint* nodes, ulong node_words, __global const uint* tsharp,
                       uint root, __global const BvhTraversalRay* rays, uint ray_count,
                       uint options, uint stack_limit, __global BvhTraversalHit* hits,
                       __global BvhRayCounters* counters, __global uint* streams,
                       __global const ulong* stream_offsets, uint record_streams,
                       uint rays_per_item, uint interleave) {
    const ulong first = (ulong)get_global_id(0) * rays_per_item;
    if (first >= ray_count) return;
    const ulong end = min(first + rays_per_item, (ulong)ray_count);
    bvh_u32 words[4];
    for (uint i = 0; i < 4u; ++i) words[i] = tsharp[i];
    const BvhDescriptor desc = bvh_descriptor_decode(words);
    BvhNodeMemory memory;
    memory.words = nodes;
    memory.word_count = node_words;
    if (interleave && !record_streams) {
        traverse_interleaved(&memory, &desc, root, rays, first, end, options, stack_limit, hits,
                             counters, streams);
        return;
    }
    for (ulong index = first; index < end; ++index) {
        BvhTraversalRay query = rays[index];
        BvhTraversalHit hit;
        BvhRayCounters counter;
        __global uint* stream = streams;
        uint capacity = 0u;
        if (record_streams) {
            stream = streams + stream_offsets[index];
            capacity = (uint)(stream_offsets[index + 1] - stream_offsets[index]);
        }
        bvh_traverse(&memory, &desc, root, &query, options, stack_limit, stream, capacity, &hit,
                     &counter);
        hits[index] = hit;
        counters[index] = counter;
    }
}
