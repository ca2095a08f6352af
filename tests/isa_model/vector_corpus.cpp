#include "vector_corpus.h"

#include <cmath>
#include <cstring>
#include <limits>
#include <random>

#include "isa_test_util.h"

namespace bvhsim::isa::test {
namespace {

class CaseGenerator {
  public:
    explicit CaseGenerator(uint32_t seed) : m_random(seed) {}

    // Mostly ordinary values, often a hard one: zeros of both signs, infinities, NaN,
    // denormals, the float range's ends.
    float value(float scale = 8.0f) {
        static const float special[] = {
            0.0f,          -0.0f,     1.0f,    -1.0f,    kInf,   -kInf, kNaN,   f32(1), -f32(1),
            f32(0x7fffff), 0x1p-126f, 3.4e38f, -3.4e38f, 1e-38f, 3e38f, -3e38f, 0.5f};
        if (pick(8) == 0) return special[pick(sizeof special / sizeof special[0])];
        return std::uniform_real_distribution<float>(-scale, scale)(m_random);
    }
    uint32_t pick(uint32_t n) {
        return std::uniform_int_distribution<uint32_t>(0, n - 1)(m_random);
    }

    std::vector<uint32_t> node() {
        std::vector<uint32_t> words(32);
        for (auto& word : words) word = bits(value());
        switch (pick(4)) {
            case 0: {  // a box32 with sensible boxes, some slots empty
                std::vector<Box> boxes;
                const uint32_t count = pick(5);
                for (uint32_t i = 0; i < count; ++i) {
                    Box b;
                    for (int a = 0; a < 3; ++a) {
                        b.min[a] = value();
                        b.max[a] = pick(6) == 0 ? b.min[a] : b.min[a] + std::fabs(value(4.0f));
                    }
                    boxes.push_back(b);
                }
                words = box32_node(boxes, {13, 21, 29, 37}, pick(16));
                words.resize(32);
                break;
            }
            case 1: {  // a triangle node whose triangle sits around the ray's target area
                words = triangle_node({value(), value(), value()}, {value(), value(), value()},
                                      {value(), value(), value()},
                                      pick(4) == 0 ? pick(256) * 0x01010101u : 9u);
                words.resize(32, 0u);
                break;
            }
            default:  // raw words: box16, triangle types 1..3, garbage
                words[0] = 13;
                words[1] = 21;
                words[2] = pick(2) ? 29 : BVH_INVALID_NODE;
                words[3] = BVH_INVALID_NODE;
                words[BVH_BOX32_EMISSIVE_MASK_WORD] = pick(16);
                break;
        }
        return words;
    }

    IsaCase make() {
        IsaCase c;
        c.memory = node();
        BvhDescriptor desc = bvh_descriptor_default(pick(8) == 0 ? 0 : 1);
        desc.box_grow = pick(4) == 0 ? pick(256) : 6;
        desc.box_sort = pick(5) != 0;
        desc.triangle_return_mode = pick(2);
        c.tsharp = encode_descriptor(desc);
        static const uint32_t pointers[] = {0, 1, 2, 3, 4, 5, 5, 5, 6, 7, 13, 0xffffffffu};
        BvhRay ray =
            make_ray({value(), value(), value()}, {value(), value(), value()}, value(50.0f));
        if (pick(3) == 0) ray.extent = kInf;
        if (pick(10) == 0) ray.inv_dir[pick(3)] = value();  // inv_dir used as given
        c.vgprs.resize(BVH_VGPRS);
        c.vgprs[0] = pointers[pick(sizeof pointers / sizeof pointers[0])];
        bvh_ray_to_vgprs(&ray, c.vgprs.data() + 1);
        c.lod = pick(4) == 0
                    ? BvhLodOperands{0, 0, 0u, 0.0f, 0u}
                    : BvhLodOperands{std::fabs(value(2.0f)), std::fabs(value(1.0f)), 0u, 0.0f, 0u};
        c.options.triangle_test = pick(2) ? TriangleTest::kWatertight : TriangleTest::kEmulation;
        return c;
    }

  private:
    std::mt19937 m_random;
};

}  // namespace

std::vector<IsaCase> instruction_corpus(size_t random_cases) {
    CaseGenerator generator(20220310);  // the paper's publication date
    std::vector<IsaCase> cases;
    cases.reserve(random_cases);
    for (size_t i = 0; i < random_cases; ++i) cases.push_back(generator.make());
    return cases;
}

}  // namespace bvhsim::isa::test
