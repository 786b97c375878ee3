// The rotating object: an OBJ file (tinyobjloader) turned into flat-shaded triangles with a colour
// per face from its materials' Kd. GL-free. The default model is assets/airplane.obj.
#pragma once

#include <glm/vec3.hpp>

#include <cstddef>
#include <string>
#include <vector>

namespace slerpviz {

struct MeshVertex {
    glm::vec3 pos;
    glm::vec3 normal;
    glm::vec3 color;
};

// Triangles (3 vertices each), centred on the bounding box centre and scaled so that the farthest
// vertex is at kModelRadius (frame.hpp): any model fits inside the unit sphere.
struct MeshData {
    std::vector<MeshVertex> vertices;
};

// A model's limits (README: Scene files, Limits), checked on the OBJ's text before it is parsed
// and refused (65): tinyobjloader and the mesh take ~900 bytes and ~13 us a triangle (1 M
// triangles: 0.9 GB, 13 s; 8 M faces were over 4.3 GB), and it triangulates a face in time
// quadratic in its vertices (one face of 10^6 vertices: over 2 minutes). Faces count as the
// triangles they make (a face of n vertices makes n - 2), so that the limit bounds the mesh
// whatever the faces' sizes. A model for a lecture has thousands of triangles, a scanned one
// (the Stanford dragon) 870,000; a face of 256 vertices is a round cap's.
inline constexpr size_t kMaxModelTriangles = 1000000;
inline constexpr size_t kMaxFaceVertices = 256;

enum class ModelFailure { None, Missing, Invalid }; // Missing: no such file / unreadable

struct ModelLoad {
    bool ok = false;
    MeshData mesh;
    ModelFailure failure = ModelFailure::None;
    std::string error; // when !ok: names the file and the problem
};

// airplane.obj in the asset folder (io/data_dir.hpp's assetDir()).
std::string defaultModelPath();
ModelLoad loadObjModel(const std::string& path);

} // namespace slerpviz
