#include "bvhsim/traversal/ray_batches.h"

#include <algorithm>
#include <cmath>

namespace bvhsim::traversal {
BvhTraversalRay make_ray(glm::vec3 origin, glm::vec3 dir, float extent,
                         const traversal::RayCone& cone, uint32_t flags) {
    BvhTraversalRay ray{};
    for (int a = 0; a < 3; ++a) {
        ray.origin[a] = origin[a];
        ray.dir[a] = dir[a];
    }
    ray.extent = extent;
    ray.flags = flags & ~BVH_RAY_LOD;
    set_cone(ray, cone);
    return ray;
}

void set_cone(BvhTraversalRay& ray, const traversal::RayCone& cone) {
    ray.lod_tan = cone.tan_theta;
    ray.lod_width = cone.width;
    ray.flags = (ray.flags & ~BVH_RAY_LOD) | (cone.lod_enabled() ? BVH_RAY_LOD : 0u);
    traversal::apply_accept_policy(ray,
                                   cone.lod_enabled() ? cone.accept : traversal::AcceptPolicy{});
}

void orthonormal_basis(glm::vec3 n, glm::vec3& t, glm::vec3& b) {
    const float sign = std::copysign(1.0f, n.z);
    const float a = -1.0f / (sign + n.z);
    const float c = n.x * n.y * a;
    t = glm::vec3(1.0f + sign * n.x * n.x * a, sign * c, -sign * n.x);
    b = glm::vec3(c, sign + n.y * n.y * a, -n.y);
}

std::vector<BvhTraversalRay> camera_rays(const scene::Camera& camera, int width, int height,
                                         const RandomKey& key, bool jitter, size_t first_pixel,
                                         size_t count) {
    std::vector<BvhTraversalRay> rays;
    const size_t columns = static_cast<size_t>(std::max(width, 0));
    const size_t pixels = columns * static_cast<size_t>(std::max(height, 0));
    const size_t begin = std::min(first_pixel, pixels);
    const size_t end = begin + std::min(count, pixels - begin);
    rays.reserve(end - begin);
    const glm::vec3 forward = glm::normalize(camera.look_direction);
    const glm::vec3 right = glm::normalize(glm::cross(forward, camera.up));
    const glm::vec3 up = glm::cross(right, forward);
    const float tan_half = std::tan(glm::radians(camera.vertical_fov_degrees) * 0.5f);
    const float aspect = static_cast<float>(width) / static_cast<float>(height);
    for (size_t pixel = begin; pixel < end; ++pixel) {
        const int x = static_cast<int>(pixel % columns);
        const int y = static_cast<int>(pixel / columns);
        RandomKey pixel_key = key;
        pixel_key.pixel = static_cast<uint32_t>(y * width + x);
        const float jx = jitter ? random_float(pixel_key, 0) : 0.5f;
        const float jy = jitter ? random_float(pixel_key, 1) : 0.5f;
        const float sx = (2.0f * (x + jx) / width - 1.0f) * tan_half * aspect;
        const float sy = (1.0f - 2.0f * (y + jy) / height) * tan_half;
        const glm::vec3 dir = glm::normalize(forward + sx * right + sy * up);
        rays.push_back(make_ray(camera.position, dir, INFINITY, traversal::camera_cone(), 0u));
    }
    return rays;
}

SurfacePoint surface_point(const scene::Scene& scene, const bvh::BvhImage& image,
                           const BvhTraversalRay& ray, const BvhTraversalHit& hit) {
    SurfacePoint point;
    if (hit.kind == BVH_HIT_NONE) return point;
    const glm::vec3 origin(ray.origin[0], ray.origin[1], ray.origin[2]);
    const glm::vec3 dir(ray.dir[0], ray.dir[1], ray.dir[2]);
    point.position = origin + hit.t * dir;
    if (hit.kind == BVH_HIT_TRIANGLE) {
        const uint32_t triangle = image.triangle_order.at(hit.primitive);
        const glm::vec3 a = scene.vertex(triangle, 0), b = scene.vertex(triangle, 1),
                        c = scene.vertex(triangle, 2);
        point.position = a + hit.u * (b - a) + hit.v * (c - a);
        point.normal = glm::cross(b - a, c - a);
    } else {
        point.normal = traversal::proxy_face_normal(hit.face, dir);
    }
    const float length = glm::length(point.normal);
    if (!(length > 0.0f) || !std::isfinite(length)) return point;
    point.normal /= length;
    if (glm::dot(point.normal, dir) > 0.0f) point.normal = -point.normal;
    point.valid = true;
    return point;
}

glm::vec3 cosine_hemisphere(glm::vec3 normal, float u1, float u2) {
    const float r = std::sqrt(u1);
    const float phi = 6.28318530717958647692f * u2;
    glm::vec3 t, b;
    orthonormal_basis(normal, t, b);
    const float z = std::sqrt(std::max(0.0f, 1.0f - u1));
    return glm::normalize(r * std::cos(phi) * t + r * std::sin(phi) * b + z * normal);
}

BvhTraversalRay ao_ray(const SurfacePoint& point, const RandomKey& key, int r, float offset,
                       float length, const traversal::RayCone& cone) {
    const auto d = static_cast<uint32_t>(2 + 2 * r);
    const glm::vec3 dir =
        cosine_hemisphere(point.normal, random_float(key, d), random_float(key, d + 1));
    return make_ray(point.position + point.normal * offset, dir, length, cone, BVH_RAY_ANY_HIT);
}

std::vector<BvhTraversalRay> ao_rays(std::span<const SurfacePoint> points,
                                     const AoSettings& settings, float scene_size,
                                     const RandomKey& key, std::vector<uint32_t>* origins_of,
                                     uint32_t first_pixel) {
    std::vector<BvhTraversalRay> rays;
    const traversal::RayCone cone =
        traversal::ao_cone(settings.angle_degrees, settings.width, settings.accept);
    if (origins_of) origins_of->clear();
    const float offset = settings.offset * scene_size;
    for (size_t i = 0; i < points.size(); ++i) {
        if (!points[i].valid) continue;
        RandomKey point_key = key;
        point_key.pixel = first_pixel + static_cast<uint32_t>(i);
        // A batch has one sample per point, so its AO rays are numbered by the key's sample
        // (a render numbers its spp samples there and gives its AO rays successive dimensions).
        for (int r = 0; r < settings.rays_per_hit; ++r) {
            RandomKey ray_key = point_key;
            ray_key.sample = static_cast<uint32_t>(r);
            rays.push_back(ao_ray(points[i], ray_key, 0, offset, settings.length, cone));
            if (origins_of) origins_of->push_back(static_cast<uint32_t>(i));
        }
    }
    return rays;
}

}  // namespace bvhsim::traversal
