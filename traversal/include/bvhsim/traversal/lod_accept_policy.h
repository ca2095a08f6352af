// The LOD acceptance policy a ray's image_bvh_intersect_ray_lod applies (docs/lod_policies.md):
// which size test decides that a box child is small enough in the ray's cone to be the hit.
// The rules live in the shared instruction core (isa_model/core/bvh_lod_policy_reference.h);
// this is the host side: the names the CLI takes (`NAME[:PARAM=V,...]`), their canonical
// spelling in stats and rows (`lod_policy`), and the approxParams words a ray carries.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "bvh_traverse_reference.h"

namespace bvhsim::traversal {

enum class AcceptKind { kPaper, kDither, kDistance, kCoverage };

struct AcceptPolicy {
    AcceptKind kind = AcceptKind::kPaper;
    float spread = 0.5f;   ///< dither: s, the threshold's relative spread, in [0, 1]
    bool at_exit = false;  ///< distance: the cone's width at the exit (true) or entry distance
    bool descend = false;  ///< coverage: a proxy drawn out is descended into (miss=descend)

    /// The canonical spelling: "paper", "dither:spread=0.5", "distance:at=entry",
    /// "coverage:miss=pass".
    std::string name() const;
    /// The approxParams policy word (BVH_LOD_POLICY_* and its option bit).
    uint32_t word() const;
    /// The approxParams real parameter (dither: the spread; otherwise 0).
    float param() const;
    /// Ray-accelerator cycles the policy adds to the paper's LOD test on a box node, which the
    /// timing model adds to ray_accelerator.lod_extra_latency (docs/lod_policies.md, an [A]
    /// with a range there): dither 1 (one more fp32 product per child), distance 0 (the slab
    /// test's t_enter or t_exit times |dir| in place of |c|, no longer a path), coverage 1 (the
    /// draw: a hash and an integer compare after the size test; its table read is charged as
    /// memory traffic, a stream entry of its own).
    uint64_t extra_test_cycles() const;
    /// Whether the policy reads the coverage table (coverage only), so that a run under it
    /// needs the table built (bvh::BuildConfig::coverage_table).
    bool reads_coverage() const { return kind == AcceptKind::kCoverage; }
    bool operator==(const AcceptPolicy&) const = default;
};

/// "paper", "dither[:spread=S]", "distance[:at=entry|exit]" or "coverage[:miss=pass|descend]";
/// throws std::invalid_argument
/// with a one-line message on anything else.
AcceptPolicy parse_accept_policy(std::string_view text);

/// A comma-separated list of policies (the sweep's --policies), in order, without duplicates;
/// an item with '=' and no ':' is a further parameter of the policy before it
/// ("paper,dither:spread=0.5,distance:at=exit").
std::vector<AcceptPolicy> parse_accept_policies(std::string_view text);

/// Whether any of `policies` reads the coverage table (a sweep's --policies).
bool any_reads_coverage(const std::vector<AcceptPolicy>& policies);

/// The ray's random value of approxParams: a hash of its origin and direction bits, as a shader
/// would draw it from the ray it already has, so it is the same on every backend, thread count
/// and piece split, and differs between the seeds that give different rays.
uint32_t ray_random(const BvhTraversalRay& ray);

/// Writes the policy's approxParams into the ray: the policy word into its flags, the parameter,
/// and ray_random. The paper's rule writes zeros, as every ray before policies had.
void apply_accept_policy(BvhTraversalRay& ray, const AcceptPolicy& policy);

}  // namespace bvhsim::traversal
