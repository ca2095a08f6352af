// host_properties.h: the properties of the machine bvhsim runs on that its run-time choices
// depend on (which vector clone, how many rays in flight), read once.
//
// A host-dependent choice may change how fast a result comes, never its bits: every clone
// performs the same IEEE operations (isa_model/core/bvh_platform.h).
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace bvhsim::host {

struct HostProperties {
    std::string cpu_model;  ///< the CPU's brand string ("AMD EPYC"), "unknown" without one
    unsigned logical_cpus = 1;
    std::size_t l1d_bytes = 0;  ///< data cache of one core; 0: not reported
    std::size_t l2_bytes = 0;   ///< of one core
    std::size_t l3_bytes = 0;   ///< of one instance (shared by several cores); 0: none
    // The vector extensions the CPU and the operating system both support.
    bool sse4_2 = false, avx = false, avx2 = false, fma = false;
    bool avx512f = false, avx512bw = false, avx512dq = false, avx512vl = false;

    /// AVX-512 F, BW, DQ and VL together: the subset the AVX-512 clones are compiled for.
    bool avx512() const { return avx512f && avx512bw && avx512dq && avx512vl; }
    /// The widest vector the clones can use: 512, 256 (AVX2) or 128 bits.
    unsigned vector_bits() const { return avx512() ? 512 : avx2 ? 256 : 128; }
    /// The largest cache reported (L3, else L2); 0 when none is.
    std::size_t last_level_cache_bytes() const { return l3_bytes ? l3_bytes : l2_bytes; }
    /// The extensions present, lower case and space-separated ("sse4.2 avx avx2 fma avx512f").
    std::string isa_extensions() const;
};

/// This machine's properties, queried on first use.
const HostProperties& host_properties();

/// Queries them again (what host_properties() caches), from CPUID and the kernel's sysfs.
HostProperties query_host_properties();

/// A sysfs cache size ("32K", "1024K", "32768K", "2M") in bytes; 0 when unreadable.
std::size_t parse_cache_size(std::string_view text);

}  // namespace bvhsim::host
