/*
 * traverse.cl: Listing 1 (traversal/core/bvh_traverse.h), one work item per ray, on the node
 * memory image. The same loop runs on the cpu backend; the two agree bit for bit.
 */
#pragma OPENCL FP_CONTRACT OFF
#include "bvh_traverse.h"

__kernel void traverse(__global const uint* nodes, ulong node_words, __global const uint* tsharp,
                       uint root, __global const BvhTraversalRay* rays, uint ray_count,
                       uint options, uint stack_limit, __global BvhTraversalHit* hits,
                       __global BvhRayCounters* counters, __global uint* streams,
                       __global const ulong* stream_offsets, uint record_streams) {
    const size_t index = get_global_id(0);
    if (index >= ray_count) return;
    bvh_u32 words[4];
    for (uint i = 0; i < 4u; ++i) words[i] = tsharp[i];
    const BvhDescriptor desc = bvh_descriptor_decode(words);
    BvhNodeMemory memory;
    memory.words = nodes;
    memory.word_count = node_words;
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
