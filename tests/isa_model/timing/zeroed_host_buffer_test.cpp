// The zero-filled buffers of the timing model's cache sets: an empty cache is all zero bytes, so
// a buffer must be zero however it was allocated (calloc below 2 MiB, mapped huge pages above),
// 64 B aligned (a set's tags fill one host line), and a copy must be its own memory.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>

#include "bvhsim/timing/zeroed_host_buffer.h"

namespace bvhsim::timing {
namespace {

TEST(ZeroedHostBuffer, ZeroAlignedAndCopiedApart) {
    for (const size_t bytes :
         {size_t{2}, size_t{4096}, (size_t{2} << 20) + 192, size_t{16} << 20}) {
        ZeroedHostBuffer buffer(bytes);
        ASSERT_EQ(buffer.size(), bytes);
        EXPECT_EQ(reinterpret_cast<uintptr_t>(buffer.data()) % 64, 0u) << bytes;
        EXPECT_TRUE(std::all_of(buffer.data(), buffer.data() + bytes, [](uint8_t b) {
            return b == 0;
        })) << bytes;
        buffer.data()[0] = 1;
        buffer.data()[bytes - 1] = 2;
        ZeroedHostBuffer copy(buffer);
        copy.data()[0] = 3;
        EXPECT_EQ(buffer.data()[0], 1);
        EXPECT_EQ(copy.data()[bytes - 1], 2);
        ZeroedHostBuffer moved(std::move(copy));
        EXPECT_EQ(moved.data()[0], 3);
        buffer = moved;
        EXPECT_EQ(buffer.data()[0], 3);
        EXPECT_NE(buffer.data(), moved.data());
    }
    EXPECT_EQ(ZeroedHostBuffer(0).size(), 0u);
}

}  // namespace
}  // namespace bvhsim::timing
