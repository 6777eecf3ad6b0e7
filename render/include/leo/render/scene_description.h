#pragma once
// What a scene is made of, as plain data: meshes with materials, grouped into rigid groups that move
// together (the static room is group ""; the mock-up and each arm link are named groups), and lights.
// It is built once into a render::Scene and then rendered from const.
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "leo/render/lights/light.h"
#include "leo/render/materials/material.h"

namespace leo::render {

struct TriangleMesh {
  std::vector<Eigen::Vector3f> positions;
  std::vector<Eigen::Vector3f> normals;  // per vertex, optional (flat shading when empty)
  // Per vertex, optional: texture coordinates (glTF TEXCOORD_0: origin top-left, v down) and
  // tangents (glTF TANGENT: xyz along +u, w = ±1 so that the bitangent w · normal × tangent points
  // up the image, along -v).
  std::vector<Eigen::Vector2f> uvs;
  std::vector<Eigen::Vector4f> tangents;
  std::vector<std::array<std::uint32_t, 3>> triangles;
};

struct ShapeDesc {
  std::string name;
  TriangleMesh mesh;            // in the group's frame
  int material = 0;             // index into SceneDescription::materials
  std::uint32_t object_id = 0;  // written to the object-id AOV (0 = background)
  std::string group;            // "" for static geometry
};

struct SceneDescription {
  std::vector<MaterialDesc> materials;
  std::vector<ShapeDesc> shapes;
  std::vector<SunDesc> suns;
  std::vector<PanelDesc> panels;
  std::vector<SpotDesc> spots;
};

// Simple meshes for benches and analytic test scenes.
TriangleMesh makeRectangle(double width_m, double height_m);                           // in z = 0, normal +z, centred; uv (0,0) at (-x, +y)
TriangleMesh makeBox(const Eigen::Vector3d& size_m);                                   // centred, outward normals
TriangleMesh makeAnnulus(double inner_radius_m, double outer_radius_m, int segments);  // z = 0, normal +z
TriangleMesh transformed(const TriangleMesh& mesh, const Eigen::Isometry3d& t);
// Per-vertex tangents from the texture coordinates (each triangle's ∂p/∂u, area-weighted, made
// orthogonal to the vertex normal), for meshes that have UVs but no TANGENT. Needs uvs.
void computeTangents(TriangleMesh& mesh);

}  // namespace leo::render
