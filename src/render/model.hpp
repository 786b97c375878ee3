// The rotating object: an OBJ file (tinyobjloader) turned into flat-shaded triangles with a colour
// per face from its materials' Kd. GL-free. The default model is assets/airplane.obj.
#pragma once

#include <glm/vec3.hpp>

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
