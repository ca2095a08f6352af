// The shared core compiled as OpenCL C 1.2 on PoCL (or any OpenCL device) must give every
// result and approx word the C++ model and the instruction's reference form give, for the whole
// instruction corpus.
#include <gtest/gtest.h>

#include <cstring>

#include "bvh_isa_record.h"
#include "bvhsim/opencl/opencl_runtime.h"
#include "isa_model/isa_test_util.h"
#include "isa_model/vector_corpus.h"

namespace bvhsim::isa::test {
namespace {

std::vector<uint32_t> records_for(const std::vector<IsaCase>& cases, bool lod) {
    std::vector<uint32_t> records(cases.size() * BVH_ISA_RECORD_WORDS, 0u);
    for (size_t i = 0; i < cases.size(); ++i) {
        uint32_t* record = records.data() + i * BVH_ISA_RECORD_WORDS;
        const IsaCase& c = cases[i];
        std::copy(c.memory.begin(), c.memory.end(), record + BVH_ISA_RECORD_MEMORY_WORD);
        std::copy(c.tsharp.begin(), c.tsharp.end(), record + BVH_ISA_RECORD_TSHARP_WORD);
        std::copy(c.vgprs.begin(), c.vgprs.end(), record + BVH_ISA_RECORD_VGPR_WORD);
        record[BVH_ISA_RECORD_FLAGS_WORD] = lod ? BVH_ISA_FLAG_LOD : 0u;
        record[BVH_ISA_RECORD_OPTIONS_WORD] = c.options.core_flags();
        record[BVH_ISA_RECORD_LOD_WORD] = bits(c.lod.tan_half_angle);
        record[BVH_ISA_RECORD_LOD_WORD + 1] = bits(c.lod.width);
        record[BVH_ISA_RECORD_POLICY_WORD] = c.lod.policy;
        record[BVH_ISA_RECORD_POLICY_WORD + 1] = bits(c.lod.param);
        record[BVH_ISA_RECORD_POLICY_WORD + 2] = c.lod.random;
    }
    return records;
}

std::vector<uint32_t> run_on_device(opencl::Runtime& runtime, const std::vector<uint32_t>& records,
                                    size_t count) {
    auto input = runtime.buffer(CL_MEM_READ_ONLY, records.size() * 4, records.data());
    auto output = runtime.buffer(CL_MEM_WRITE_ONLY, count * BVH_ISA_RECORD_OUTPUT_WORDS * 4);
    auto kernel = runtime.kernel("isa_eval.cl", "isa_eval");
    cl_mem in = input.get(), out = output.get();
    opencl::check(clSetKernelArg(kernel.get(), 0, sizeof in, &in), "clSetKernelArg");
    opencl::check(clSetKernelArg(kernel.get(), 1, sizeof out, &out), "clSetKernelArg");
    runtime.run(kernel.get(), count);
    std::vector<uint32_t> words(count * BVH_ISA_RECORD_OUTPUT_WORDS);
    runtime.read(output.get(), words.size() * 4, words.data());
    return words;
}

TEST(IsaEvalOpenCl, EveryWordMatchesTheCppModel) {
    std::string why_not;
    auto runtime = opencl::Runtime::create(&why_not);
    if (!runtime) GTEST_SKIP() << "no OpenCL platform: " << why_not;
    std::printf("OpenCL device: %s\n", runtime->device_name().c_str());
    const std::vector<IsaCase> cases = instruction_corpus();
    for (bool lod : {false, true}) {
        const auto outputs = run_on_device(*runtime, records_for(cases, lod), cases.size());
        size_t mismatches = 0;
        for (size_t i = 0; i < cases.size(); ++i) {
            const IsaCase& c = cases[i];
            const BvhDescriptor desc = decode_descriptor(c.tsharp);
            const RayOperands op = decode_vgprs(c.vgprs, false);
            const InstructionResult expected =
                lod ? image_bvh_intersect_ray_lod(c.memory, desc, op, c.lod, c.options)
                    : image_bvh_intersect_ray(c.memory, desc, op, c.options);
            // The device runs the tuned box paths as OpenCL C: its words are also the
            // reference form's (bvh_intersect_reference.h).
            const InstructionResult reference = run_reference(
                c.memory, op.node_pointer, op.ray, desc, lod ? &c.lod : nullptr, c.options);
            InstructionResult actual;
            std::memcpy(actual.result.data(), &outputs[i * 8], 16);
            std::memcpy(actual.approx.data(), &outputs[i * 8 + 4], 16);
            if ((actual != expected || actual != reference) && ++mismatches <= 5)
                ADD_FAILURE() << "case " << i << (lod ? " (lod)" : "") << ": node_ptr "
                              << op.node_pointer << ", result[0] device 0x" << std::hex
                              << actual.result[0] << " cpu 0x" << expected.result[0]
                              << ", approx[0] device 0x" << actual.approx[0] << " cpu 0x"
                              << expected.approx[0];
        }
        EXPECT_EQ(mismatches, 0u) << "of " << cases.size() << (lod ? " LOD" : " baseline")
                                  << " instructions";
    }
}

TEST(IsaEvalOpenCl, KernelSourceResolvesEveryCoreHeader) {
    const std::string source = opencl::resolve_kernel_source("isa_eval.cl");
    EXPECT_EQ(source.find("#include \""), std::string::npos);
    EXPECT_NE(source.find("bvh_intersect("), std::string::npos);
    EXPECT_NE(source.find("FP_CONTRACT OFF"), std::string::npos);
}

}  // namespace
}  // namespace bvhsim::isa::test
