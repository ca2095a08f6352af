// The 29-bit distance code of docs/instruction.md §14, checked over every non-negative float.
#include <gtest/gtest.h>

#include <cmath>

#include "isa_test_util.h"

namespace bvhsim::isa::test {
namespace {

TEST(Dist29, SpecialValues) {
    EXPECT_EQ(bvh_dist29_encode(0.0f), 0u);
    EXPECT_EQ(bvh_dist29_encode(-0.0f), 0u) << "-0 is taken as +0";
    EXPECT_EQ(bits(bvh_dist29_decode(bvh_dist29_encode(kInf))), BVH_F32_POS_INF);
    EXPECT_EQ(bvh_dist29_encode(kInf), 0x1fe00000u);
    EXPECT_EQ(bvh_dist29_decode(bvh_dist29_encode(1.0f)), 1.0f);
}

TEST(Dist29, ExhaustiveOverEveryNonNegativeFloat) {
    // Monotone, conservative (decode <= t), error < 2^-21 relative for normal t and at most
    // 3 * 2^-149 absolute for subnormal t, every code within 29 bits, 0 and +inf exact.
    uint32_t previous_code = 0;
    uint64_t violations = 0;
    for (uint64_t u = 0; u <= BVH_F32_POS_INF; ++u) {
        const float t = f32(static_cast<uint32_t>(u));
        const uint32_t code = bvh_dist29_encode(t);
        const float decoded = bvh_dist29_decode(code);
        bool ok = code >= previous_code && code <= 0x1fffffffu && decoded <= t;
        if (t >= 0x1p-126f && std::isfinite(t))
            ok = ok && (static_cast<double>(t) - decoded) / t < 0x1p-21;
        else if (std::isfinite(t))
            ok = ok && (static_cast<double>(t) - decoded) <= 3.0 * 0x1p-149;
        else
            ok = ok && decoded == t;
        violations += ok ? 0 : 1;
        if (!ok && violations < 5) ADD_FAILURE() << "t bits 0x" << std::hex << u;
        previous_code = code;
    }
    EXPECT_EQ(violations, 0u);
}

}  // namespace
}  // namespace bvhsim::isa::test
