// The instruction model alone: box32 nodes, triangle nodes and the extended instruction per
// second, on operands taken from real traversal (the loft's AO rays against its nodes).
#include <benchmark/benchmark.h>

#include "bench_fixtures.h"
#include "bvhsim/isa/instruction.h"

namespace bvhsim::bench {
namespace {

struct Operands {
    std::vector<uint32_t> pointers;
    std::vector<BvhRay> rays;
};

// The first box32 and triangle node each AO ray visits, paired with that ray.
const Operands& operands(bool triangles) {
    static Operands box, tri;
    Operands& out = triangles ? tri : box;
    if (!out.rays.empty()) return out;
    const BenchScene& s = bench_scene("loft");
    const auto& words = s.build.image.words;
    for (size_t i = 0; i < s.ao.size() && out.rays.size() < 65536; ++i) {
        const BvhRay ray = bvh_traversal_operands(&s.ao[i]);
        // Box: the root's children's children (a real mid-tree node); triangle: node at offset i.
        const uint32_t pointer =
            triangles ? 0u : words[(bvh_node_byte_offset(words[i % 4]) / 4) + (i / 4) % 4];
        if (!triangles && bvh_node_type(pointer) != BVH_NODE_BOX32) continue;
        out.pointers.push_back(triangles ? 0u : pointer);
        out.rays.push_back(ray);
    }
    if (triangles) {  // triangle node pointers: scan the image for them
        out.pointers.clear();
        for (uint64_t word = 0; word + 16 <= words.size() && out.pointers.size() < out.rays.size();
             word += 16) {
            // A triangle node holds its identity ID dword at byte 60 and is not a box32 half.
            if (words[word + BVH_TRIANGLE_ID_WORD] == BVH_TRIANGLE_ID_IDENTITY)
                out.pointers.push_back(static_cast<uint32_t>(word * 4 >> 3));
        }
        out.rays.resize(out.pointers.size());
    }
    return out;
}

// `cached`: the same box32 node (the root) for every ray, so the node sits in L1 and only the
// instruction's compute cost is measured.
void run(benchmark::State& state, bool triangles, bool lod, bool cached) {
    const Operands& ops = operands(triangles);
    const auto& words = bench_scene("loft").build.image.words;
    const BvhDescriptor desc = bvh_descriptor_default(words.size() / 16 - 1);
    const BvhLodOperands cone{0.57735026f, 0.0f, 0u, 0.0f, 0u};
    size_t i = 0;
    for (auto _ : state) {
        const isa::RayOperands op{cached ? BVH_NODE_BOX32 : ops.pointers[i], ops.rays[i]};
        const auto r = lod ? isa::image_bvh_intersect_ray_lod(words, desc, op, cone)
                           : isa::image_bvh_intersect_ray(words, desc, op);
        benchmark::DoNotOptimize(r);
        i = i + 1 == ops.rays.size() ? 0 : i + 1;
    }
    state.SetItemsProcessed(state.iterations());
}

BENCHMARK_CAPTURE(run, box32, false, false, false)->Name("Instruction/box32");
BENCHMARK_CAPTURE(run, triangle, true, false, false)->Name("Instruction/triangle");
BENCHMARK_CAPTURE(run, box32_lod, false, true, false)->Name("Instruction/box32_lod");
BENCHMARK_CAPTURE(run, box32_cached, false, false, true)->Name("Instruction/box32_cached");
BENCHMARK_CAPTURE(run, box32_lod_cached, false, true, true)->Name("Instruction/box32_lod_cached");

}  // namespace
}  // namespace bvhsim::bench
