// The glTF mock-up loader, on .glb bytes and on .gltf text alike (the first byte picks).
#include <cstddef>
#include <cstdint>

#include "fuzz_input_file.h"
#include "leo/core/error.h"
#include "leo/render/assets/gltf_mesh.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const bool binary = size > 0 && data[0] == 'g';
  try {
    leo::render::loadGltfMeshes(leo::fuzz::writeInput(binary ? "m.glb" : "m.gltf", data, size));
  } catch (const leo::InputError&) {
  }
  return 0;
}
