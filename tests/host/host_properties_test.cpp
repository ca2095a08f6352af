// host/: the properties of the machine, against what the kernel and the compiler report.
#include "bvhsim/host/host_properties.h"

#include <gtest/gtest.h>

#include <fstream>
#include <thread>

namespace bvhsim::host {
namespace {

TEST(HostProperties, CacheSizesParseAsSysfsWritesThem) {
    EXPECT_EQ(parse_cache_size("32K"), 32u << 10);
    EXPECT_EQ(parse_cache_size("32768K"), 32u << 20);
    EXPECT_EQ(parse_cache_size("2M"), 2u << 20);
    EXPECT_EQ(parse_cache_size("512"), 512u);
    EXPECT_EQ(parse_cache_size(""), 0u);
    EXPECT_EQ(parse_cache_size("K"), 0u);
    EXPECT_EQ(parse_cache_size("12Q"), 0u);
}

TEST(HostProperties, AreQueriedOnceAndNameTheMachine) {
    const HostProperties& host = host_properties();
    EXPECT_EQ(&host, &host_properties());
    EXPECT_FALSE(host.cpu_model.empty());
    EXPECT_EQ(host.logical_cpus, std::max(1u, std::thread::hardware_concurrency()));
    // A cache hierarchy grows outwards where it is reported.
    if (host.l1d_bytes && host.l2_bytes) {
        EXPECT_LT(host.l1d_bytes, host.l2_bytes);
    }
    if (host.l2_bytes && host.l3_bytes) {
        EXPECT_LT(host.l2_bytes, host.l3_bytes);
    }
    EXPECT_EQ(host.last_level_cache_bytes(), host.l3_bytes ? host.l3_bytes : host.l2_bytes);
}

TEST(HostProperties, LastLevelCacheIsTheKernelsWhereItReportsOne) {
    std::ifstream size("/sys/devices/system/cpu/cpu0/cache/index3/size");
    std::ifstream level("/sys/devices/system/cpu/cpu0/cache/index3/level");
    std::string text, level_text;
    if (!(size >> text) || !(level >> level_text) || level_text != "3")
        GTEST_SKIP() << "no L3 in sysfs";
    EXPECT_EQ(host_properties().l3_bytes, parse_cache_size(text));
}

TEST(HostProperties, VectorWidthFollowsTheExtensions) {
    HostProperties p;
    EXPECT_EQ(p.vector_bits(), 128u);
    EXPECT_EQ(p.isa_extensions(), "");
    p.avx2 = p.fma = true;
    EXPECT_EQ(p.vector_bits(), 256u);
    p.avx512f = p.avx512bw = p.avx512dq = true;
    EXPECT_EQ(p.vector_bits(), 256u);  // without VL the 128- and 256-bit forms are missing
    p.avx512vl = true;
    EXPECT_EQ(p.vector_bits(), 512u);
    EXPECT_EQ(p.isa_extensions(), "avx2 fma avx512f avx512bw avx512dq avx512vl");
}

#if defined(__x86_64__)
TEST(HostProperties, ExtensionsAreTheCompilersRunTimeChecks) {
    const HostProperties& host = host_properties();
    EXPECT_EQ(host.avx2, static_cast<bool>(__builtin_cpu_supports("avx2")));
    EXPECT_EQ(host.avx512f, static_cast<bool>(__builtin_cpu_supports("avx512f")));
    EXPECT_TRUE(host.sse4_2 || !host.avx2);  // every AVX2 CPU has SSE4.2
}
#endif

}  // namespace
}  // namespace bvhsim::host
