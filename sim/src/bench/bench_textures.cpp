// Its own object file: the texture check links OpenImageIO, which `leosim events` (the lean front,
// which loads scenarios through bench_scene.cpp) must not load.
#include "leo/sim/bench/bench_scene.h"

#include "leo/render/textures/texture_library.h"

namespace leo::sim {

void checkBenchTextures(const MockupLook& look) {
  render::TextureLibrary scratch;
  for (const auto& [name, m] : look.augmentation.panels) {
    if (!m.albedo_texture.empty()) scratch.add(m.albedo_texture, m.albedo_texture_srgb);
    if (!m.normal_texture.empty()) scratch.add(m.normal_texture, false);
  }
}

}  // namespace leo::sim
