// Zero-filled, 64 B aligned host memory (zeroed_host_buffer.h).
#include "bvhsim/timing/zeroed_host_buffer.h"

#include <cstdlib>
#include <cstring>
#include <new>
#include <utility>
#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace bvhsim::timing {
namespace {

constexpr size_t kAlignment = 64;
constexpr size_t kHugePage = size_t{2} << 20;  // x86-64 and AArch64 (4 KiB granule)

uint8_t* align_up(void* p, size_t alignment) {
    const auto address = reinterpret_cast<uintptr_t>(p);
    return reinterpret_cast<uint8_t*>((address + alignment - 1) / alignment * alignment);
}

}  // namespace

ZeroedHostBuffer::ZeroedHostBuffer(size_t bytes) : m_size(bytes) {
    if (bytes == 0) return;
#if defined(__linux__)
    if (bytes >= kHugePage) {  // anonymous pages are zero; one huge page per 2 MiB touched
        m_mapped_bytes = bytes + kHugePage;
        void* p = mmap(nullptr, m_mapped_bytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS,
                       -1, 0);
        if (p == MAP_FAILED) throw std::bad_alloc();
        m_mapping = p;
        m_data = align_up(p, kHugePage);
        madvise(m_data, (bytes + kHugePage - 1) / kHugePage * kHugePage, MADV_HUGEPAGE);
        return;
    }
#endif
    m_mapping = std::calloc(bytes + kAlignment, 1);  // glibc: no memset for fresh pages
    if (m_mapping == nullptr) throw std::bad_alloc();
    m_data = align_up(m_mapping, kAlignment);
}

ZeroedHostBuffer::ZeroedHostBuffer(const ZeroedHostBuffer& other) : ZeroedHostBuffer(other.m_size) {
    if (m_size > 0) std::memcpy(m_data, other.m_data, m_size);
}

ZeroedHostBuffer::~ZeroedHostBuffer() {
    if (m_mapping == nullptr) return;
#if defined(__linux__)
    if (m_mapped_bytes > 0) {
        munmap(m_mapping, m_mapped_bytes);
        return;
    }
#endif
    std::free(m_mapping);
}

void ZeroedHostBuffer::swap(ZeroedHostBuffer& other) noexcept {
    std::swap(m_data, other.m_data);
    std::swap(m_mapping, other.m_mapping);
    std::swap(m_mapped_bytes, other.m_mapped_bytes);
    std::swap(m_size, other.m_size);
}

}  // namespace bvhsim::timing
