#pragma once
// Triangle meshes from glTF 2.0 files (.gltf or .glb) through tinygltf: every triangle primitive of
// the default scene, with the node hierarchy's transforms applied (so the result is in the asset's
// root frame), its normals, texture coordinates (TEXCOORD_0) and tangents, and the name of its
// material so a scene can map it to a leosim material.
#include <filesystem>
#include <string>
#include <vector>

#include "leo/render/scene_description.h"

namespace leo::render {

struct GltfPrimitive {
  std::string node;      // the node's name, or "node<N>"
  std::string material;  // the glTF material's name, "" when it has none
  TriangleMesh mesh;     // in the asset's root frame (metres)
};

// Throws InputError naming the file for a missing or malformed asset, a primitive that is not made
// of triangles, or an accessor that does not fit its buffer.
std::vector<GltfPrimitive> loadGltfMeshes(const std::filesystem::path& path);

// Writes primitives as one glTF 2.0 asset (binary when the name ends in .glb): one node per
// primitive (named by `node`), materials by name, positions, normals, uvs, tangents and 32-bit indices. The bytes
// depend only on the input, so generated assets are reproducible. Written atomically.
void writeGltfMeshes(const std::filesystem::path& path, const std::vector<GltfPrimitive>& primitives);

}  // namespace leo::render
