#include "leo/render/assets/gltf_mesh.h"

#include <fmt/format.h>
#include <tiny_gltf.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <map>
#include <type_traits>

#include "leo/core/atomic_file.h"
#include "leo/core/error.h"

namespace leo::render {
namespace {

// glTF nodes carry either a matrix or translation · rotation · scale.
Eigen::Matrix4d localTransform(const tinygltf::Node& n) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  if (n.matrix.size() == 16) {
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) m(r, c) = n.matrix[static_cast<size_t>(4 * c + r)];
    return m;
  }
  Eigen::Affine3d t = Eigen::Affine3d::Identity();
  if (n.translation.size() == 3) t.translate(Eigen::Vector3d(n.translation[0], n.translation[1], n.translation[2]));
  if (n.rotation.size() == 4) t.rotate(Eigen::Quaterniond(n.rotation[3], n.rotation[0], n.rotation[1], n.rotation[2]).normalized());
  if (n.scale.size() == 3) t.scale(Eigen::Vector3d(n.scale[0], n.scale[1], n.scale[2]));
  return t.matrix();
}

class Reader {
 public:
  Reader(const tinygltf::Model& model, std::string file) : model_(model), file_(std::move(file)) {}

  std::vector<Eigen::Vector3f> vec3(int accessor_index, const std::string& what) const {
    const auto& a = accessor(accessor_index, what);
    if (a.type != TINYGLTF_TYPE_VEC3 || a.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT) fail(fmt::format("{} must be float VEC3", what));
    checkSpan(a, 12);
    std::vector<Eigen::Vector3f> out(a.count);
    forEach(a, 12, [&](size_t i, const unsigned char* p) { std::memcpy(out[i].data(), p, 12); });
    return out;
  }

  // Floats, or unsigned bytes/shorts normalised to [0, 1] (glTF allows both for TEXCOORD_n).
  template <int N>
  std::vector<Eigen::Matrix<float, N, 1>> floats(int accessor_index, int type, const std::string& what) const {
    const auto& a = accessor(accessor_index, what);
    const int c = a.componentType;
    const size_t size = c == TINYGLTF_COMPONENT_TYPE_FLOAT                              ? 4
                        : (c == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT && a.normalized) ? 2
                        : (c == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && a.normalized)  ? 1
                                                                                        : 0;
    if (a.type != type || !size) fail(fmt::format("{} must be float VEC{} (or normalised unsigned byte/short)", what, N));
    checkSpan(a, N * size);
    std::vector<Eigen::Matrix<float, N, 1>> out(a.count);
    forEach(a, N * size, [&](size_t i, const unsigned char* p) {
      for (int k = 0; k < N; ++k) {
        if (size == 4) {
          std::memcpy(&out[i][k], p + 4 * k, 4);
        } else if (size == 2) {
          std::uint16_t v;
          std::memcpy(&v, p + 2 * k, 2);
          out[i][k] = static_cast<float>(v) / 65535.0f;
        } else {
          out[i][k] = static_cast<float>(p[k]) / 255.0f;
        }
      }
    });
    return out;
  }

  std::vector<std::uint32_t> indices(int accessor_index) const {
    const auto& a = accessor(accessor_index, "indices");
    if (a.type != TINYGLTF_TYPE_SCALAR) fail("indices must be SCALAR");
    const size_t size = a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE    ? 1
                        : a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT ? 2
                        : a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT   ? 4
                                                                                    : 0;
    if (!size) fail("indices must be unsigned 8, 16 or 32-bit integers");
    checkSpan(a, size);
    std::vector<std::uint32_t> out(a.count);
    forEach(a, size, [&](size_t i, const unsigned char* p) {
      std::uint32_t v = 0;
      std::memcpy(&v, p, size);  // little-endian, as glTF requires
      out[i] = v;
    });
    return out;
  }

  [[noreturn]] void fail(const std::string& why) const { throw InputError(file_ + ": " + why); }

 private:
  const tinygltf::Accessor& accessor(int index, const std::string& what) const {
    if (index < 0 || static_cast<size_t>(index) >= model_.accessors.size())
      fail(fmt::format("{} names accessor {} that does not exist", what, index));
    return model_.accessors[static_cast<size_t>(index)];
  }

  // Where accessor a's elements lie in its buffer, checked against the buffer and its view before
  // anything is allocated for them: a count of 10^12 in a few bytes of JSON is refused, not tried.
  struct Span {
    const unsigned char* first;
    size_t stride;
  };
  Span checkSpan(const tinygltf::Accessor& a, size_t element_size) const {
    if (a.bufferView < 0 || static_cast<size_t>(a.bufferView) >= model_.bufferViews.size())
      fail("an accessor has no buffer view (sparse accessors are not supported)");
    const auto& view = model_.bufferViews[static_cast<size_t>(a.bufferView)];
    if (view.buffer < 0 || static_cast<size_t>(view.buffer) >= model_.buffers.size()) fail("a buffer view names a missing buffer");
    const auto& buffer = model_.buffers[static_cast<size_t>(view.buffer)].data;
    const size_t stride = view.byteStride ? view.byteStride : element_size;
    const size_t view_end = std::min(buffer.size(), view.byteOffset + view.byteLength);
    const size_t begin = view.byteOffset + a.byteOffset;
    // In division, so that no product of the file's numbers can wrap around.
    if (a.count > 0 && (view.byteOffset + view.byteLength < view.byteOffset || begin < view.byteOffset || begin > view_end ||
                        element_size > view_end - begin || (a.count - 1) > (view_end - begin - element_size) / stride))
      fail(fmt::format("an accessor of {} elements runs past the end of its buffer ({} bytes)", a.count, buffer.size()));
    return {buffer.data() + begin, stride};
  }

  template <class F>
  void forEach(const tinygltf::Accessor& a, size_t element_size, F&& f) const {
    const Span span = checkSpan(a, element_size);
    for (size_t i = 0; i < a.count; ++i) f(i, span.first + i * span.stride);
  }

  const tinygltf::Model& model_;
  std::string file_;
};

void collect(const tinygltf::Model& model, const Reader& reader, int node_index, const Eigen::Matrix4d& parent, int depth,
             std::vector<GltfPrimitive>& out) {
  if (depth > 64) reader.fail("the node hierarchy is deeper than 64 (a cycle?)");
  if (node_index < 0 || static_cast<size_t>(node_index) >= model.nodes.size())
    reader.fail(fmt::format("node {} does not exist", node_index));
  const tinygltf::Node& node = model.nodes[static_cast<size_t>(node_index)];
  const Eigen::Matrix4d world = parent * localTransform(node);
  if (node.mesh >= 0) {
    if (static_cast<size_t>(node.mesh) >= model.meshes.size())
      reader.fail(fmt::format("node {} names mesh {} that does not exist", node_index, node.mesh));
    const Eigen::Matrix3d normal_from = world.topLeftCorner<3, 3>().inverse().transpose();
    for (const auto& prim : model.meshes[static_cast<size_t>(node.mesh)].primitives) {
      if (prim.mode != TINYGLTF_MODE_TRIANGLES)
        reader.fail(fmt::format("mesh {} has a primitive that is not TRIANGLES (mode {})", node.mesh, prim.mode));
      const auto pos = prim.attributes.find("POSITION");
      if (pos == prim.attributes.end()) reader.fail(fmt::format("mesh {} has a primitive without POSITION", node.mesh));
      GltfPrimitive g;
      g.node = node.name.empty() ? fmt::format("node{}", node_index) : node.name;
      if (prim.material >= 0 && static_cast<size_t>(prim.material) < model.materials.size())
        g.material = model.materials[static_cast<size_t>(prim.material)].name;
      for (const auto& p : reader.vec3(pos->second, "POSITION"))
        g.mesh.positions.push_back((world * p.cast<double>().homogeneous()).head<3>().cast<float>());
      if (const auto n = prim.attributes.find("NORMAL"); n != prim.attributes.end()) {
        for (const auto& v : reader.vec3(n->second, "NORMAL"))
          g.mesh.normals.push_back((normal_from * v.cast<double>()).normalized().cast<float>());
        if (g.mesh.normals.size() != g.mesh.positions.size())
          reader.fail(fmt::format("mesh {}: NORMAL and POSITION counts differ", node.mesh));
      }
      if (const auto t = prim.attributes.find("TEXCOORD_0"); t != prim.attributes.end()) {
        g.mesh.uvs = reader.floats<2>(t->second, TINYGLTF_TYPE_VEC2, "TEXCOORD_0");
        if (g.mesh.uvs.size() != g.mesh.positions.size())
          reader.fail(fmt::format("mesh {}: TEXCOORD_0 and POSITION counts differ", node.mesh));
      }
      if (const auto t = prim.attributes.find("TANGENT"); t != prim.attributes.end()) {
        // Tangents are directions in the surface: they go with the linear part, and a mirroring
        // transform flips the bitangent's handedness.
        const double handedness = world.topLeftCorner<3, 3>().determinant() < 0.0 ? -1.0 : 1.0;
        for (const auto& v : reader.floats<4>(t->second, TINYGLTF_TYPE_VEC4, "TANGENT")) {
          const Eigen::Vector3d dir = (world.topLeftCorner<3, 3>() * v.head<3>().cast<double>()).normalized();
          g.mesh.tangents.emplace_back(static_cast<float>(dir.x()), static_cast<float>(dir.y()), static_cast<float>(dir.z()),
                                       static_cast<float>(handedness * (v.w() < 0.0f ? -1.0 : 1.0)));
        }
        if (g.mesh.tangents.size() != g.mesh.positions.size())
          reader.fail(fmt::format("mesh {}: TANGENT and POSITION counts differ", node.mesh));
      }
      std::vector<std::uint32_t> idx;
      if (prim.indices >= 0) {
        idx = reader.indices(prim.indices);
      } else {
        idx.resize(g.mesh.positions.size());
        for (size_t i = 0; i < idx.size(); ++i) idx[i] = static_cast<std::uint32_t>(i);
      }
      if (idx.size() % 3 != 0) reader.fail(fmt::format("mesh {}: {} indices is not a whole number of triangles", node.mesh, idx.size()));
      // A mirroring transform flips the winding; keep triangles facing the way their normals do.
      const bool flip = world.topLeftCorner<3, 3>().determinant() < 0.0;
      for (size_t i = 0; i < idx.size(); i += 3) {
        for (size_t k = 0; k < 3; ++k)
          if (idx[i + k] >= g.mesh.positions.size())
            reader.fail(fmt::format("mesh {}: index {} is past its {} vertices", node.mesh, idx[i + k], g.mesh.positions.size()));
        g.mesh.triangles.push_back(flip ? std::array<std::uint32_t, 3>{idx[i], idx[i + 2], idx[i + 1]}
                                        : std::array<std::uint32_t, 3>{idx[i], idx[i + 1], idx[i + 2]});
      }
      out.push_back(std::move(g));
    }
  }
  for (int child : node.children) collect(model, reader, child, world, depth + 1, out);
}

}  // namespace

namespace {
// The .glb container, checked before tinygltf 2.7 (Debian 12) reads it: a crafted chunk length
// made it copy past the file's bytes (found by tests/fuzz). Header: magic "glTF", version 2, total
// length; then a JSON chunk and at most one BIN chunk, each length + type + data, 4-byte aligned.
void checkGlbContainer(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto u32 = [&](size_t at) {
    std::uint32_t v = 0;
    std::memcpy(&v, bytes.data() + at, 4);
    return v;
  };
  const auto fail = [&](const std::string& why) { throw InputError(path.string() + ": not a valid glTF 2.0 binary (" + why + ")"); };
  if (bytes.size() < 20 || u32(0) != 0x46546C67u || u32(4) != 2) fail("no glTF 2 header");
  if (u32(8) != bytes.size()) fail(fmt::format("the header says {} bytes, the file has {}", u32(8), bytes.size()));
  size_t at = 12;
  for (int chunk = 0; at < bytes.size(); ++chunk) {
    if (bytes.size() - at < 8) fail("a truncated chunk header");
    const std::uint32_t length = u32(at), type = u32(at + 4);
    if (length > bytes.size() - at - 8) fail(fmt::format("chunk {} of {} bytes runs past the end", chunk, length));
    if ((chunk == 0 && type != 0x4E4F534Au) || (chunk == 1 && type != 0x004E4942u) || chunk > 1)
      fail(fmt::format("unexpected chunk {}", chunk));
    at += 8 + length;
    if (at % 4 != 0) fail(fmt::format("chunk {} is not 4-byte aligned", chunk));
  }
}
}  // namespace

std::vector<GltfPrimitive> loadGltfMeshes(const std::filesystem::path& path) {
  const std::string file = path.string();
  if (!std::filesystem::is_regular_file(path)) throw InputError(file + ": no such glTF asset");
  tinygltf::TinyGLTF loader;
  tinygltf::Model model;
  std::string err, warn;
  const bool binary = path.extension() == ".glb";
  if (binary) checkGlbContainer(path);
  const bool ok = binary ? loader.LoadBinaryFromFile(&model, &err, &warn, file) : loader.LoadASCIIFromFile(&model, &err, &warn, file);
  if (!ok) {
    // tinygltf quotes what it last read, raw bytes of a broken file among it: the line stays one
    // line of printable text, and short.
    std::string why;
    for (const char c : err.empty() ? std::string("unreadable") : err) why += (c >= ' ' && c <= '~') ? c : (c == '\n' ? ' ' : '?');
    while (!why.empty() && why.back() == ' ') why.pop_back();
    if (why.size() > 300) why = why.substr(0, 300) + "...";
    throw InputError(file + ": not a valid glTF 2.0 " + (binary ? "binary" : "file") + " (" + why + ")");
  }
  const Reader reader(model, file);
  std::vector<GltfPrimitive> out;
  const int scene = model.defaultScene >= 0 ? model.defaultScene : 0;
  if (model.scenes.empty()) {
    for (size_t n = 0; n < model.nodes.size(); ++n) collect(model, reader, static_cast<int>(n), Eigen::Matrix4d::Identity(), 0, out);
  } else {
    if (static_cast<size_t>(scene) >= model.scenes.size()) reader.fail(fmt::format("default scene {} does not exist", scene));
    for (int n : model.scenes[static_cast<size_t>(scene)].nodes) collect(model, reader, n, Eigen::Matrix4d::Identity(), 0, out);
  }
  if (out.empty()) reader.fail("has no triangle meshes");
  return out;
}

void writeGltfMeshes(const std::filesystem::path& path, const std::vector<GltfPrimitive>& primitives) {
  tinygltf::Model model;
  model.asset.version = "2.0";
  model.asset.generator = "leosim";
  tinygltf::Buffer buffer;
  std::map<std::string, int> material_index;
  tinygltf::Scene scene;
  auto append = [&](const void* data, size_t bytes) {
    const size_t offset = buffer.data.size();
    buffer.data.resize(offset + bytes);
    std::memcpy(buffer.data.data() + offset, data, bytes);
    while (buffer.data.size() % 4) buffer.data.push_back(0);  // keep every view 4-byte aligned
    return offset;
  };
  auto addAccessor = [&](size_t offset, size_t bytes, int target, int component, int type, size_t count) {
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = offset;
    view.byteLength = bytes;
    view.target = target;
    model.bufferViews.push_back(view);
    tinygltf::Accessor a;
    a.bufferView = static_cast<int>(model.bufferViews.size() - 1);
    a.componentType = component;
    a.type = type;
    a.count = count;
    model.accessors.push_back(a);
    return static_cast<int>(model.accessors.size() - 1);
  };
  // A float vertex attribute (VEC2/3/4 of Eigen fixed-size vectors) as its own view and accessor.
  auto addFloatAttribute = [&](const auto& values, int type) {
    constexpr size_t kComponents = std::decay_t<decltype(values)>::value_type::SizeAtCompileTime;
    std::vector<float> flat(kComponents * values.size());
    for (size_t i = 0; i < values.size(); ++i) std::memcpy(&flat[kComponents * i], values[i].data(), kComponents * 4);
    return addAccessor(append(flat.data(), flat.size() * 4), flat.size() * 4, TINYGLTF_TARGET_ARRAY_BUFFER, TINYGLTF_COMPONENT_TYPE_FLOAT,
                       type, values.size());
  };
  for (const auto& p : primitives) {
    tinygltf::Primitive prim;
    prim.mode = TINYGLTF_MODE_TRIANGLES;
    const size_t nv = p.mesh.positions.size();
    const int pos_acc = addFloatAttribute(p.mesh.positions, TINYGLTF_TYPE_VEC3);
    // glTF requires POSITION bounds.
    Eigen::Vector3f lo = Eigen::Vector3f::Constant(std::numeric_limits<float>::max()), hi = -lo;
    for (const auto& v : p.mesh.positions) lo = lo.cwiseMin(v), hi = hi.cwiseMax(v);
    model.accessors[static_cast<size_t>(pos_acc)].minValues = {lo.x(), lo.y(), lo.z()};
    model.accessors[static_cast<size_t>(pos_acc)].maxValues = {hi.x(), hi.y(), hi.z()};
    prim.attributes["POSITION"] = pos_acc;
    if (p.mesh.normals.size() == nv) prim.attributes["NORMAL"] = addFloatAttribute(p.mesh.normals, TINYGLTF_TYPE_VEC3);
    if (p.mesh.uvs.size() == nv) prim.attributes["TEXCOORD_0"] = addFloatAttribute(p.mesh.uvs, TINYGLTF_TYPE_VEC2);
    if (p.mesh.tangents.size() == nv) prim.attributes["TANGENT"] = addFloatAttribute(p.mesh.tangents, TINYGLTF_TYPE_VEC4);
    std::vector<std::uint32_t> idx;
    for (const auto& t : p.mesh.triangles) idx.insert(idx.end(), t.begin(), t.end());
    prim.indices = addAccessor(append(idx.data(), idx.size() * 4), idx.size() * 4, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER,
                               TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TYPE_SCALAR, idx.size());
    if (!p.material.empty()) {
      auto [it, added] = material_index.emplace(p.material, static_cast<int>(model.materials.size()));
      if (added) {
        tinygltf::Material m;
        m.name = p.material;
        model.materials.push_back(m);
      }
      prim.material = it->second;
    }
    tinygltf::Mesh mesh;
    mesh.name = p.node;
    mesh.primitives.push_back(prim);
    model.meshes.push_back(mesh);
    tinygltf::Node node;
    node.name = p.node;
    node.mesh = static_cast<int>(model.meshes.size() - 1);
    model.nodes.push_back(node);
    scene.nodes.push_back(static_cast<int>(model.nodes.size() - 1));
  }
  model.buffers.push_back(buffer);
  model.scenes.push_back(scene);
  model.defaultScene = 0;
  const bool binary = path.extension() == ".glb";
  const std::filesystem::path tmp = temporaryPathFor(path);
  if (!path.parent_path().empty()) std::filesystem::create_directories(path.parent_path());
  tinygltf::TinyGLTF writer;
  // Buffers are embedded (in the .glb's binary chunk, or as a data URI) so the asset is one file.
  if (!writer.WriteGltfSceneToFile(&model, tmp.string(), true, true, !binary, binary)) {
    std::error_code ignored;
    std::filesystem::remove(tmp, ignored);
    throw InputError(path.string() + ": cannot write glTF");
  }
  std::filesystem::rename(tmp, path);
}

}  // namespace leo::render
