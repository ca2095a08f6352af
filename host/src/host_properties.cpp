// host_properties.cpp: see host_properties.h.
//
// The cache sizes come from the kernel's sysfs (/sys/devices/system/cpu/cpu0/cache/index*/),
// which reads CPUID's cache leaves per cache (leaf 4 on Intel, 0x8000001D on AMD). glibc's
// sysconf(_SC_LEVEL3_CACHE_SIZE) is the fallback only: on an AMD EPYC virtual machine whose
// sysfs and lscpu say 32 MiB of L3, it reports 320 MiB, and a rule that compares a node image
// with the cache would then never see the image outgrow it.
#include "bvhsim/host/host_properties.h"

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <fstream>
#include <thread>
#include <utility>

#if defined(__x86_64__) || defined(__i386__)
#include <cpuid.h>
#endif

namespace bvhsim::host {
namespace {

std::string read_line(const std::string& path) {
    std::ifstream file(path);
    std::string line;
    std::getline(file, line);
    return line;
}

std::string trimmed(std::string text) {
    const auto first = text.find_first_not_of(" \t");
    if (first == std::string::npos) return "";
    const auto last = text.find_last_not_of(" \t");
    return text.substr(first, last - first + 1);
}

// CPUID leaves 0x80000002..4: the 48-character brand string (Intel SDM Vol. 2A, CPUID).
std::string cpuid_brand() {
#if defined(__x86_64__) || defined(__i386__)
    unsigned regs[12] = {};
    if (__get_cpuid_max(0x80000000u, nullptr) < 0x80000004u) return "";
    for (unsigned leaf = 0; leaf < 3; ++leaf)
        __get_cpuid(0x80000002u + leaf, &regs[4 * leaf], &regs[4 * leaf + 1], &regs[4 * leaf + 2],
                    &regs[4 * leaf + 3]);
    std::string brand(reinterpret_cast<const char*>(regs), sizeof regs);
    return trimmed(brand.substr(0, brand.find('\0')));
#else
    return "";
#endif
}

std::string cpuinfo_model() {
    std::ifstream file("/proc/cpuinfo");
    for (std::string line; std::getline(file, line);) {
        const auto colon = line.find(':');
        const std::string key = trimmed(line.substr(0, colon));
        if (colon != std::string::npos && (key == "model name" || key == "Processor"))
            return trimmed(line.substr(colon + 1));
    }
    return "";
}

// The extensions, as GCC's and Clang's run-time checks see them: they test the CPUID bits and
// that the operating system saves the vector state (XCR0), as the clones' resolvers do.
void query_isa(HostProperties& p) {
#if defined(__x86_64__) || defined(__i386__)
    __builtin_cpu_init();  // may run before the library's own initialisation
    p.sse4_2 = __builtin_cpu_supports("sse4.2");
    p.avx = __builtin_cpu_supports("avx");
    p.avx2 = __builtin_cpu_supports("avx2");
    p.fma = __builtin_cpu_supports("fma");
    p.avx512f = __builtin_cpu_supports("avx512f");
    p.avx512bw = __builtin_cpu_supports("avx512bw");
    p.avx512dq = __builtin_cpu_supports("avx512dq");
    p.avx512vl = __builtin_cpu_supports("avx512vl");
#else
    (void)p;
#endif
}

// Sizes of cpu0's caches from sysfs; true when any was found.
bool query_caches_sysfs(HostProperties& p) {
    bool found = false;
    for (int index = 0; index < 16; ++index) {
        const std::string dir =
            "/sys/devices/system/cpu/cpu0/cache/index" + std::to_string(index) + "/";
        const std::string level = read_line(dir + "level"), type = read_line(dir + "type");
        const std::size_t size = parse_cache_size(read_line(dir + "size"));
        if (level.empty() || size == 0 || type == "Instruction") continue;
        found = true;
        if (level == "1") p.l1d_bytes = size;
        if (level == "2") p.l2_bytes = size;
        if (level == "3") p.l3_bytes = size;
    }
    return found;
}

[[maybe_unused]] std::size_t sysconf_bytes(int name) {
    const long size = sysconf(name);
    return size > 0 ? static_cast<std::size_t>(size) : 0;
}

void query_caches(HostProperties& p) {
    if (query_caches_sysfs(p)) return;
#if defined(_SC_LEVEL1_DCACHE_SIZE) && defined(_SC_LEVEL2_CACHE_SIZE) && \
    defined(_SC_LEVEL3_CACHE_SIZE)
    p.l1d_bytes = sysconf_bytes(_SC_LEVEL1_DCACHE_SIZE);
    p.l2_bytes = sysconf_bytes(_SC_LEVEL2_CACHE_SIZE);
    p.l3_bytes = sysconf_bytes(_SC_LEVEL3_CACHE_SIZE);
#endif
}

}  // namespace

std::size_t parse_cache_size(std::string_view text) {
    std::size_t value = 0, digits = 0;
    while (digits < text.size() && std::isdigit(static_cast<unsigned char>(text[digits])))
        value = value * 10 + static_cast<std::size_t>(text[digits++] - '0');
    if (digits == 0) return 0;
    const std::string_view unit = text.substr(digits);
    if (unit.empty()) return value;
    if (unit == "K") return value << 10;
    if (unit == "M") return value << 20;
    if (unit == "G") return value << 30;
    return 0;
}

std::string HostProperties::isa_extensions() const {
    const std::pair<bool, const char*> names[] = {{sse4_2, "sse4.2"},     {avx, "avx"},
                                                  {avx2, "avx2"},         {fma, "fma"},
                                                  {avx512f, "avx512f"},   {avx512bw, "avx512bw"},
                                                  {avx512dq, "avx512dq"}, {avx512vl, "avx512vl"}};
    std::string out;
    for (const auto& [present, name] : names)
        if (present) out += (out.empty() ? "" : " ") + std::string(name);
    return out;
}

HostProperties query_host_properties() {
    HostProperties p;
    p.cpu_model = cpuid_brand();
    if (p.cpu_model.empty()) p.cpu_model = cpuinfo_model();
    if (p.cpu_model.empty()) p.cpu_model = "unknown";
    p.logical_cpus = std::max(1u, std::thread::hardware_concurrency());
    query_isa(p);
    query_caches(p);
    return p;
}

const HostProperties& host_properties() {
    static const HostProperties properties = query_host_properties();
    return properties;
}

}  // namespace bvhsim::host
