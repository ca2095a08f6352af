// The host the benchmarks ran on, in the JSON's "context" (scripts/bench_summary.py puts it in
// summary.json and the README's speed table): ratios against Embree depend on the vector
// extensions and the caches of the machine, so a figure without its host means little.
#include <benchmark/benchmark.h>

#include <string>

#include "bvhsim/host/host_properties.h"

namespace bvhsim::bench {
namespace {

// Google Benchmark keeps the custom context behind a pointer that is zero before any static
// initialiser runs, so adding to it from one is safe.
[[maybe_unused]] const bool kHostContext = [] {
    const host::HostProperties& host = host::host_properties();
    benchmark::AddCustomContext("host_cpu_model", host.cpu_model);
    benchmark::AddCustomContext("host_isa", host.isa_extensions());
    benchmark::AddCustomContext("host_vector_bits", std::to_string(host.vector_bits()));
    benchmark::AddCustomContext("host_logical_cpus", std::to_string(host.logical_cpus));
    benchmark::AddCustomContext("host_l1d_bytes", std::to_string(host.l1d_bytes));
    benchmark::AddCustomContext("host_l2_bytes", std::to_string(host.l2_bytes));
    benchmark::AddCustomContext("host_l3_bytes", std::to_string(host.l3_bytes));
    return true;
}();

}  // namespace
}  // namespace bvhsim::bench
