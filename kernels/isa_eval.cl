/*
 * isa_eval.cl: evaluates one instruction per work item from bvh_isa_record.h records, through
 * the same shared core as the C++ model, so the two can be compared word for word.
 */
#pragma OPENCL FP_CONTRACT OFF
#include "bvh_intersect.h"
#include "bvh_isa_record.h"

__kernel void isa_eval(__global const uint* records, __global uint* outputs) {
    const size_t index = get_global_id(0);
    __global const uint* record = records + index * BVH_ISA_RECORD_WORDS;
    bvh_u32 tsharp[4];
    bvh_u32 vgprs[BVH_VGPRS];
    bvh_u32 result[4];
    bvh_u32 approx[4];
    bvh_u32 i;
    for (i = 0u; i < 4u; ++i) tsharp[i] = record[BVH_ISA_RECORD_TSHARP_WORD + i];
    for (i = 0u; i < BVH_VGPRS; ++i) vgprs[i] = record[BVH_ISA_RECORD_VGPR_WORD + i];

    BvhDescriptor desc = bvh_descriptor_decode(tsharp);
    BvhRay ray = bvh_ray_from_vgprs(vgprs + 1);
    BvhLodOperands lod;
    lod.tan_half_angle = as_float(record[BVH_ISA_RECORD_LOD_WORD]);
    lod.width = as_float(record[BVH_ISA_RECORD_LOD_WORD + 1u]);
    lod.policy = record[BVH_ISA_RECORD_POLICY_WORD];
    lod.param = as_float(record[BVH_ISA_RECORD_POLICY_WORD + 1u]);
    lod.random = record[BVH_ISA_RECORD_POLICY_WORD + 2u];
    const bvh_u32 flags = record[BVH_ISA_RECORD_FLAGS_WORD];
    BvhNodeMemory memory;
    memory.words = record + BVH_ISA_RECORD_MEMORY_WORD;
    memory.word_count = BVH_ISA_RECORD_MEMORY_WORDS;
    memory.coverage = memory.words; /* a vector has no coverage table: every coverage is full */
    memory.coverage_word_count = 0u;

    bvh_intersect(&memory, &desc, vgprs[0], &ray, &lod, (flags & BVH_ISA_FLAG_LOD) != 0u,
                  record[BVH_ISA_RECORD_OPTIONS_WORD], result, approx);
    for (i = 0u; i < 4u; ++i) {
        outputs[index * BVH_ISA_RECORD_OUTPUT_WORDS + i] = result[i];
        outputs[index * BVH_ISA_RECORD_OUTPUT_WORDS + 4u + i] = approx[i];
    }
}
