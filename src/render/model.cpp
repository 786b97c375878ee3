// OBJ loading through tinyobjloader, flat normals, normalisation to the model radius.
#include "model.hpp"

#include "frame.hpp"

#include "io/data_dir.hpp"
#include "io/files.hpp"
#include "io/quote.hpp"

#include <tiny_obj_loader.h>

#include <glm/geometric.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>

namespace slerpviz {

namespace {

// tinyobjloader's MaterialFileReader, with files read through readInputFile. A missing .mtl is
// what it always was (a warning; default colours); one that is not a regular file, or too
// large, makes the model invalid.
class BoundedMaterialReader : public tinyobj::MaterialReader {
public:
    explicit BoundedMaterialReader(std::filesystem::path dir) : dir_(std::move(dir)) {}
    bool operator()(const std::string& name, std::vector<tinyobj::material_t>* materials,
                    std::map<std::string, int>* matMap, std::string* warn, std::string* err) override {
        const std::filesystem::path file = dir_ / name;
        const InputFile in = readInputFile(file.string());
        if (!in.ok) {
            std::error_code ec;
            if (std::filesystem::exists(file, ec)) refused = in.error;
            if (warn) *warn += "material file " + name + " not loaded\n";
            return false;
        }
        std::istringstream text(in.bytes);
        tinyobj::LoadMtl(matMap, materials, &text, warn, err);
        return true;
    }
    std::string refused; // why an existing material file was refused

private:
    std::filesystem::path dir_;
};

// The OBJ's faces against the model's limits, on its text (one pass, no allocation), before
// tinyobjloader pays for them. Empty when within; else what is past, with the line.
std::string checkFaces(const std::string& text) {
    size_t triangles = 0, line = 1;
    for (size_t i = 0; i < text.size(); ++line) {
        const size_t end = std::min(text.find('\n', i), text.size());
        size_t j = i;
        while (j < end && (text[j] == ' ' || text[j] == '\t'))
            ++j;
        if (j + 1 < end && text[j] == 'f' && (text[j + 1] == ' ' || text[j + 1] == '\t')) {
            size_t corners =
                0; // whitespace-separated tokens after "f", as tinyobjloader reads them
            for (j += 1; j < end;) {
                while (j < end && std::isspace(static_cast<unsigned char>(text[j])))
                    ++j;
                if (j == end) break;
                ++corners;
                while (j < end && !std::isspace(static_cast<unsigned char>(text[j])))
                    ++j;
            }
            if (corners > kMaxFaceVertices)
                return "line " + std::to_string(line) + ": a face of " + std::to_string(corners) +
                       " vertices (at most " + std::to_string(kMaxFaceVertices) + " a face)";
            if (corners >= 3) triangles += corners - 2;
            if (triangles > kMaxModelTriangles)
                return "line " + std::to_string(line) + ": more than " +
                       std::to_string(kMaxModelTriangles) +
                       " triangles (a face of n vertices makes n - 2; the most a model may have)";
        }
        i = end + 1;
    }
    return {};
}

} // namespace

std::string defaultModelPath() {
    return assetDir() + "/airplane.obj";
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
    // The OBJ and its material files are read by us (regular files of bounded size only: a FIFO
    // would hang tinyobjloader's ifstream, /dev/zero exhaust memory), then parsed from memory.
    const std::string shown = shownPath(path); // a hostile name quoted, as readInputFile does
    const InputFile obj = readInputFile(path);
    if (!obj.ok) return fail(obj.exitCode == 66 ? ModelFailure::Missing : ModelFailure::Invalid, "model " + obj.error);

    if (const std::string e = checkFaces(obj.bytes); !e.empty())
        return fail(ModelFailure::Invalid, "model " + shown + ": " + e);

    tinyobj::attrib_t attrib;
    std::vector<tinyobj::shape_t> shapes;
    std::vector<tinyobj::material_t> materials;
    std::string warn, err;
    BoundedMaterialReader mtl(std::filesystem::path(path).parent_path());
    std::istringstream objText(obj.bytes);
    const bool ok = tinyobj::LoadObj(&attrib, &shapes, &materials, &warn, &err, &objText, &mtl, true);
    if (!mtl.refused.empty())
        return fail(ModelFailure::Invalid, "model " + shown + ": material file " + mtl.refused);
    if (!ok) {
        while (!err.empty() && err.back() == '\n') err.pop_back();
        return fail(ModelFailure::Invalid,
                    "model " + shown + ": not a valid OBJ file" +
                        (err.empty() ? "" : " (" + clipped(err, 2 * kQuoteMax) + ")"));
    }
    const size_t nv = attrib.vertices.size() / 3;
    const glm::vec3 defaultColor{0.80f, 0.80f, 0.82f};
    for (const tinyobj::shape_t& shape : shapes) {
        const auto& idx = shape.mesh.indices;
        for (size_t f = 0; f + 2 < idx.size(); f += 3) { // triangulated: 3 indices a face
            glm::vec3 p[3];
            for (int k = 0; k < 3; ++k) {
                const int vi = idx[f + size_t(k)].vertex_index;
                if (vi < 0 || size_t(vi) >= nv)
                    return fail(ModelFailure::Invalid,
                                "model " + shown +
                                    ": a face refers to a vertex that does not exist");
                p[k] = {attrib.vertices[3 * size_t(vi)], attrib.vertices[3 * size_t(vi) + 1], attrib.vertices[3 * size_t(vi) + 2]};
                if (!std::isfinite(p[k].x) || !std::isfinite(p[k].y) || !std::isfinite(p[k].z))
                    return fail(ModelFailure::Invalid,
                                "model " + shown + ": a vertex is not a finite number");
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
    if (r.mesh.vertices.empty())
        return fail(ModelFailure::Invalid, "model " + shown + ": contains no faces");

    glm::vec3 lo = r.mesh.vertices[0].pos, hi = lo;
    for (const MeshVertex& v : r.mesh.vertices) {
        lo = glm::min(lo, v.pos);
        hi = glm::max(hi, v.pos);
    }
    const glm::vec3 centre = 0.5f * (lo + hi);
    float radius = 0.0f;
    for (const MeshVertex& v : r.mesh.vertices) radius = std::max(radius, glm::length(v.pos - centre));
    if (!(radius > 0.0f)) return fail(ModelFailure::Invalid, "model " + shown + ": has no extent");
    const float k = kModelRadius / radius;
    for (MeshVertex& v : r.mesh.vertices) v.pos = (v.pos - centre) * k;
    r.ok = true;
    return r;
}

} // namespace slerpviz
