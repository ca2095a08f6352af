#include "bvhsim/traversal/embree_tracer.h"

#include <embree3/rtcore.h>

#include <cstring>
#include <limits>
#include <stdexcept>

#include "bvhsim/traversal/parallel_for.h"

namespace bvhsim::traversal {

struct EmbreeTracer::Handles {
    RTCDevice device = nullptr;
    RTCScene scene = nullptr;
    ~Handles() {
        if (scene) rtcReleaseScene(scene);
        if (device) rtcReleaseDevice(device);
    }
};

namespace {

void check_device(RTCDevice device, const char* what) {
    const RTCError error = rtcGetDeviceError(device);
    if (error != RTC_ERROR_NONE)
        throw std::runtime_error(std::string("Embree: ") + what + " failed (" +
                                 std::to_string(error) + ")");
}

// Embree intersects [tnear, tfar]; bvhsim accepts t in (0, extent): start just above 0.
RTCRay embree_ray(const BvhTraversalRay& ray) {
    RTCRay out{};
    out.org_x = ray.origin[0];
    out.org_y = ray.origin[1];
    out.org_z = ray.origin[2];
    out.dir_x = ray.dir[0];
    out.dir_y = ray.dir[1];
    out.dir_z = ray.dir[2];
    out.tnear = std::numeric_limits<float>::denorm_min();
    out.tfar = std::nextafter(ray.extent, 0.0f);
    out.mask = ~0u;
    out.flags = 0;
    return out;
}

}  // namespace

EmbreeTracer::EmbreeTracer(const scene::Scene& scene) : m_handles(std::make_unique<Handles>()) {
    m_handles->device = rtcNewDevice("verbose=0");
    if (!m_handles->device) throw std::runtime_error("Embree: rtcNewDevice failed");
    m_handles->scene = rtcNewScene(m_handles->device);
    rtcSetSceneFlags(m_handles->scene, RTC_SCENE_FLAG_ROBUST);
    rtcSetSceneBuildQuality(m_handles->scene, RTC_BUILD_QUALITY_HIGH);
    RTCGeometry geometry = rtcNewGeometry(m_handles->device, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* vertices = static_cast<float*>(
        rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                3 * sizeof(float), scene.positions.size()));
    auto* indices = static_cast<uint32_t*>(
        rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                3 * sizeof(uint32_t), scene.triangles.size()));
    check_device(m_handles->device, "buffer allocation");
    for (size_t i = 0; i < scene.positions.size(); ++i)
        std::memcpy(vertices + 3 * i, &scene.positions[i], 3 * sizeof(float));
    for (size_t i = 0; i < scene.triangles.size(); ++i) {
        indices[3 * i] = scene.triangles[i].a;
        indices[3 * i + 1] = scene.triangles[i].b;
        indices[3 * i + 2] = scene.triangles[i].c;
    }
    rtcCommitGeometry(geometry);
    rtcAttachGeometry(m_handles->scene, geometry);
    rtcReleaseGeometry(geometry);
    rtcCommitScene(m_handles->scene);
    check_device(m_handles->device, "scene build");
}

EmbreeTracer::~EmbreeTracer() = default;

EmbreeHit EmbreeTracer::intersect(const BvhTraversalRay& ray) const {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    RTCRayHit query{};
    query.ray = embree_ray(ray);
    query.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(m_handles->scene, &context, &query);
    EmbreeHit hit;
    if (query.hit.geomID == RTC_INVALID_GEOMETRY_ID) return hit;
    hit.t = query.ray.tfar;
    hit.triangle = query.hit.primID;
    hit.u = query.hit.u;
    hit.v = query.hit.v;
    return hit;
}

bool EmbreeTracer::occluded(const BvhTraversalRay& ray) const {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    RTCRay query = embree_ray(ray);
    rtcOccluded1(m_handles->scene, &context, &query);
    return query.tfar == -std::numeric_limits<float>::infinity();
}

void EmbreeTracer::trace(std::span<const BvhTraversalRay> rays, std::span<EmbreeHit> hits,
                         unsigned threads) const {
    traversal::parallel_for(rays.size(), threads, 256, [&](size_t i) {
        if (rays[i].flags & BVH_RAY_ANY_HIT) {
            hits[i] = EmbreeHit{};
            if (occluded(rays[i])) hits[i].t = 0.0f;
        } else {
            hits[i] = intersect(rays[i]);
        }
    });
}

}  // namespace bvhsim::traversal
