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
 * than the device's cache, an item steps BVH_RAYS_IN_FLIGHT rays in turn and prefetches each one's
 * next node, as the cpu backend does: bvh_traverse_in_flight (docs/traversal.md §1, "Rays in
 * flight").
 */
#pragma OPENCL FP_CONTRACT OFF
#include "bvh_traverse.h"

__kernel void traverse(__global const uint* nodes, ulong node_words, __global const uint* coverage,
                       ulong coverage_words, __global const uint* tsharp, uint root,
                       __global const BvhTraversalRay* rays, uint ray_count, uint options,
                       uint stack_limit, __global BvhTraversalHit* hits,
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
    memory.coverage = coverage;
    memory.coverage_word_count = coverage_words;
    if (interleave && !record_streams) {
        bvh_traverse_in_flight(&memory, &desc, root, rays + first, end - first, options,
                               stack_limit, hits + first, counters + first);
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
