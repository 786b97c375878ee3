// OBJ loading through tinyobjloader, flat normals, normalisation to the model radius.
#include "model.hpp"

#include "frame.hpp"

#include <tiny_obj_loader.h>

#include <glm/geometric.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#ifndef SLERPVIZ_ASSET_DIR
#error "SLERPVIZ_ASSET_DIR must be defined by the build (path of assets/)"
#endif

namespace slerpviz {

std::string defaultModelPath() {
    if (const char* env = std::getenv("SLERPVIZ_ASSET_DIR"); env && *env) return std::string(env) + "/airplane.obj";
    return std::string(SLERPVIZ_ASSET_DIR) + "/airplane.obj";
}

ModelLoad loadObjModel(const std::string& path) {
    ModelLoad r;
    auto fail = [&](ModelFailure f, const std::string& msg) {
        r.ok = false;
        r.failure = f;
        r.error = msg;
        r.mesh = {};
        return r;
    };
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) return fail(ModelFailure::Missing, "model " + path + ": no such file");
    if (!std::ifstream(path)) return fail(ModelFailure::Missing, "model " + path + ": cannot be read");

    tinyobj::attrib_t attrib;
    std::vector<tinyobj::shape_t> shapes;
    std::vector<tinyobj::material_t> materials;
    std::string warn, err;
    const std::string dir = std::filesystem::path(path).parent_path().string();
    const bool ok = tinyobj::LoadObj(&attrib, &shapes, &materials, &warn, &err, path.c_str(),
                                     dir.empty() ? nullptr : dir.c_str(), true);
    if (!ok) {
        while (!err.empty() && err.back() == '\n') err.pop_back();
        return fail(ModelFailure::Invalid, "model " + path + ": not a valid OBJ file" + (err.empty() ? "" : " (" + err + ")"));
    }
    const size_t nv = attrib.vertices.size() / 3;
    const glm::vec3 defaultColor{0.80f, 0.80f, 0.82f};
    for (const tinyobj::shape_t& shape : shapes) {
        const auto& idx = shape.mesh.indices;
        for (size_t f = 0; f + 2 < idx.size(); f += 3) { // triangulated: 3 indices a face
            glm::vec3 p[3];
            for (int k = 0; k < 3; ++k) {
                const int vi = idx[f + size_t(k)].vertex_index;
                if (vi < 0 || size_t(vi) >= nv) return fail(ModelFailure::Invalid, "model " + path + ": a face refers to a vertex that does not exist");
                p[k] = {attrib.vertices[3 * size_t(vi)], attrib.vertices[3 * size_t(vi) + 1], attrib.vertices[3 * size_t(vi) + 2]};
                if (!std::isfinite(p[k].x) || !std::isfinite(p[k].y) || !std::isfinite(p[k].z)) return fail(ModelFailure::Invalid, "model " + path + ": a vertex is not a finite number");
            }
            glm::vec3 n = glm::cross(p[1] - p[0], p[2] - p[0]);
            const float len = glm::length(n);
            if (!(len > 0.0f)) continue; // degenerate triangle: nothing to draw
            n /= len;
            glm::vec3 c = defaultColor;
            const int mid = f / 3 < shape.mesh.material_ids.size() ? shape.mesh.material_ids[f / 3] : -1;
            if (mid >= 0 && size_t(mid) < materials.size()) {
                c = {materials[size_t(mid)].diffuse[0], materials[size_t(mid)].diffuse[1], materials[size_t(mid)].diffuse[2]};
            }
            for (int k = 0; k < 3; ++k) r.mesh.vertices.push_back({p[k], n, c});
        }
    }
    if (r.mesh.vertices.empty()) return fail(ModelFailure::Invalid, "model " + path + ": contains no faces");

    glm::vec3 lo = r.mesh.vertices[0].pos, hi = lo;
    for (const MeshVertex& v : r.mesh.vertices) {
        lo = glm::min(lo, v.pos);
        hi = glm::max(hi, v.pos);
    }
    const glm::vec3 centre = 0.5f * (lo + hi);
    float radius = 0.0f;
    for (const MeshVertex& v : r.mesh.vertices) radius = std::max(radius, glm::length(v.pos - centre));
    if (!(radius > 0.0f)) return fail(ModelFailure::Invalid, "model " + path + ": has no extent");
    const float k = kModelRadius / radius;
    for (MeshVertex& v : r.mesh.vertices) v.pos = (v.pos - centre) * k;
    r.ok = true;
    return r;
}

} // namespace slerpviz
