#include "leo/render/assets/gltf_mesh.h"

#include <gtest/gtest.h>

#include "leo/core/error.h"
#include "temp_dir.h"

namespace leo::render {
namespace {
using leo::testing::TempDir;

GltfPrimitive triangle(const std::string& node, const std::string& material, const Eigen::Vector3f& offset) {
  GltfPrimitive p{node, material, {}};
  p.mesh.positions = {offset, offset + Eigen::Vector3f(1, 0, 0), offset + Eigen::Vector3f(0, 1, 0)};
  p.mesh.normals.assign(3, Eigen::Vector3f::UnitZ());
  p.mesh.uvs = {{0.0f, 1.0f}, {1.0f, 1.0f}, {0.0f, 0.0f}};
  p.mesh.tangents.assign(3, Eigen::Vector4f(1, 0, 0, 1));
  p.mesh.triangles = {{0, 1, 2}};
  return p;
}

TEST(Gltf, BinaryAndTextRoundTripPositionsNormalsAndMaterialNames) {
  TempDir dir;
  const std::vector<GltfPrimitive> in{triangle("panel", "mylar", {0, 0, 0}),
                                      triangle("ring", "retroreflective_tape", {0.5f, 0.25f, 0.01f})};
  for (const char* name : {"a.glb", "a.gltf"}) {
    const auto path = dir.path() / name;
    writeGltfMeshes(path, in);
    const auto out = loadGltfMeshes(path);
    ASSERT_EQ(out.size(), 2u) << name;
    for (size_t k = 0; k < 2; ++k) {
      EXPECT_EQ(out[k].node, in[k].node);
      EXPECT_EQ(out[k].material, in[k].material);
      EXPECT_EQ(out[k].mesh.positions, in[k].mesh.positions);
      EXPECT_EQ(out[k].mesh.normals, in[k].mesh.normals);
      EXPECT_EQ(out[k].mesh.uvs, in[k].mesh.uvs);
      EXPECT_EQ(out[k].mesh.tangents, in[k].mesh.tangents);
      EXPECT_EQ(out[k].mesh.triangles, in[k].mesh.triangles);
    }
  }
  // The same input gives the same bytes: generated assets are reproducible.
  writeGltfMeshes(dir.path() / "b.glb", in);
  EXPECT_TRUE(leo::testing::readFile(dir.path() / "a.glb") == leo::testing::readFile(dir.path() / "b.glb"));
}

TEST(Gltf, NodeTransformsAreAppliedDownTheHierarchy) {
  // A parent translated by (1, 0, 0) with a child turned 90° about z and scaled 2: the child's
  // vertex (1, 0, 0) lands at (1, 2, 0) and its normal stays +z. Written by hand as glTF JSON.
  TempDir dir;
  // One triangle: positions (0,0,0), (1,0,0), (0,1,0), normals +z; base64 of 72 little-endian floats' bytes.
  const std::string positions_b64 = "AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAAAAAAAAAAAAAAAIA/AAAAAAAAAAAAAIA/AAAAAAAAAAAAAIA/";
  const auto path = dir.write("h.gltf", R"({
  "asset": {"version": "2.0"},
  "scene": 0, "scenes": [{"nodes": [0]}],
  "nodes": [{"name": "parent", "translation": [1, 0, 0], "children": [1]},
            {"name": "child", "rotation": [0, 0, 0.70710678, 0.70710678], "scale": [2, 2, 2], "mesh": 0}],
  "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1}}]}],
  "buffers": [{"byteLength": 72, "uri": "data:application/octet-stream;base64,)" +
                                            positions_b64 + R"("}],
  "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 36}, {"buffer": 0, "byteOffset": 36, "byteLength": 36}],
  "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3", "min": [0,0,0], "max": [1,1,0]},
                {"bufferView": 1, "componentType": 5126, "count": 3, "type": "VEC3"}]
})");
  const auto out = loadGltfMeshes(path);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].node, "child");
  EXPECT_EQ(out[0].material, "");
  EXPECT_TRUE(out[0].mesh.positions[0].isApprox(Eigen::Vector3f(1, 0, 0), 1e-6f));
  EXPECT_TRUE(out[0].mesh.positions[1].isApprox(Eigen::Vector3f(1, 2, 0), 1e-6f));
  EXPECT_TRUE(out[0].mesh.positions[2].isApprox(Eigen::Vector3f(-1, 0, 0), 1e-6f));
  EXPECT_TRUE(out[0].mesh.normals[0].isApprox(Eigen::Vector3f(0, 0, 1), 1e-6f));
  ASSERT_EQ(out[0].mesh.triangles.size(), 1u);
}

TEST(Gltf, TangentsFromUvsFollowTheTextureAndGltfHandedness) {
  // The rectangle's own tangents are +x with the bitangent up the image (+y, where v decreases).
  TriangleMesh m = makeRectangle(2.0, 1.0);
  const auto given = m.tangents;
  m.tangents.clear();
  computeTangents(m);
  ASSERT_EQ(m.tangents.size(), 4u);
  for (size_t i = 0; i < 4; ++i) EXPECT_TRUE(m.tangents[i].isApprox(given[i], 1e-6f)) << i << ": " << m.tangents[i].transpose();
  // Mirrored texture (u runs along -x): the tangent turns round and the handedness flips with it.
  for (auto& uv : m.uvs) uv.x() = 1.0f - uv.x();
  computeTangents(m);
  for (const auto& t : m.tangents) EXPECT_TRUE(t.isApprox(Eigen::Vector4f(-1, 0, 0, -1), 1e-6f)) << t.transpose();
  TriangleMesh no_uv = makeAnnulus(0.1, 0.2, 8);
  EXPECT_THROW(computeTangents(no_uv), std::invalid_argument);
}

TEST(Gltf, MissingAndMalformedAssetsNameTheFile) {
  TempDir dir;
  try {
    loadGltfMeshes(dir.path() / "none.glb");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), (dir.path() / "none.glb").string() + ": no such glTF asset");
  }
  const auto junk = dir.write("junk.glb", "glTF but not really");
  try {
    loadGltfMeshes(junk);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(junk.string() + ": not a valid glTF 2.0 binary (", 0), 0u) << e.what();
  }
  const auto empty = dir.write("empty.gltf", R"({"asset": {"version": "2.0"}, "scenes": [{"nodes": []}]})");
  EXPECT_THROW(loadGltfMeshes(empty), InputError);
}

}  // namespace
}  // namespace leo::render
