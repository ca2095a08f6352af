// Zero-filled host memory for the timing model's cache sets (cache_hierarchy.h): the sets' empty
// state is all zero bytes, so a new cache costs no initialisation pass, only the kernel's zero
// pages. Buffers of 2 MiB and more (an Infinity Cache's 16 MiB of sets) are mapped and asked for
// as transparent huge pages (Linux): every simulate() builds a new machine, and with 4 KiB pages
// its lookups faulted in thousands of pages (isa_model/timing/README.md, "Speed").
#pragma once

#include <cstddef>
#include <cstdint>

namespace bvhsim::timing {

class ZeroedHostBuffer {
  public:
    ZeroedHostBuffer() = default;
    /// `bytes` zero bytes, the first on a 64 B boundary.
    explicit ZeroedHostBuffer(size_t bytes);
    ZeroedHostBuffer(const ZeroedHostBuffer& other);
    ZeroedHostBuffer(ZeroedHostBuffer&& other) noexcept { swap(other); }
    ZeroedHostBuffer& operator=(ZeroedHostBuffer other) noexcept {
        swap(other);
        return *this;
    }
    ~ZeroedHostBuffer();

    uint8_t* data() { return m_data; }
    const uint8_t* data() const { return m_data; }
    size_t size() const { return m_size; }

  private:
    void swap(ZeroedHostBuffer& other) noexcept;

    uint8_t* m_data = nullptr;  // aligned start
    void* m_mapping = nullptr;  // what to release
    size_t m_mapped_bytes = 0;  // mmap length, 0 when m_mapping came from calloc
    size_t m_size = 0;
};

}  // namespace bvhsim::timing
