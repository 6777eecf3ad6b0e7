#pragma once
// Materials as BSDFs in the local shading frame (z = shading normal, directions point away from the
// surface). One closed family, one create(): Lambertian, rough conductor (anisotropic GGX), and the
// retroreflector of the port's ring and markers.
#include <memory>
#include <optional>
#include <string>

#include "leo/render/color.h"

namespace leo::render {

struct BsdfSample {
  Eigen::Vector3d wi;
  Rgb f;       // BSDF value (for a delta lobe: the reflectance divided by cos θi)
  double pdf;  // solid-angle density (1 for a delta lobe)
  bool delta = false;
};

class Material {
 public:
  virtual ~Material() = default;
  virtual Rgb eval(const Eigen::Vector3d& wo, const Eigen::Vector3d& wi) const = 0;
  virtual double pdf(const Eigen::Vector3d& wo, const Eigen::Vector3d& wi) const = 0;
  // u: three uniforms (the first picks a lobe where there are several).
  virtual std::optional<BsdfSample> sample(const Eigen::Vector3d& wo, const Eigen::Vector3d& u) const = 0;
  virtual bool isDelta() const { return false; }
  // Lambertian: f cos θ / pdf under its own sampling is the albedo whatever the direction, so the light
  // arriving at a point can be averaged with its neighbours' and weighted back (diffuse_filter.h).
  virtual bool isDiffuse() const { return false; }
};

struct MaterialDesc {
  enum class Kind { kLambertian, kConductor, kRetroreflector };
  std::string name;
  Kind kind = Kind::kLambertian;
  Rgb albedo = Rgb::Constant(0.5);              // Lambertian
  std::string metal = "Al";                     // conductor: "Al", "Au", "Ag" (n, k at 650/550/450 nm)
  double roughness_u = 0.1, roughness_v = 0.1;  // GGX α along the tangent and bitangent
  // Retroreflector: the share and width of the retro lobe, and a clear-coat specular on top.
  double retro_reflectance = 0.6, retro_lobe_deg = 2.0, specular_reflectance = 0.04, specular_roughness = 0.05;
  // Textures, looked up at the mesh's uv × uv_scale (repeating). The albedo texture multiplies the
  // material's reflectance (any kind; values are clamped to [0, 1] so nothing gains energy); an
  // 8-bit or 16-bit file is sRGB-encoded unless albedo_texture_srgb is false, a float file linear.
  // The normal map is tangent-space as in glTF (red along +u, green up the image, blue out of the
  // surface; linear), its xy scaled by normal_scale.
  std::string albedo_texture;
  bool albedo_texture_srgb = true;
  std::string normal_texture;
  double normal_scale = 1.0;
  double uv_scale = 1.0;
  bool hasTextures() const { return !albedo_texture.empty() || !normal_texture.empty(); }
  void check() const;
};

std::unique_ptr<Material> createMaterial(const MaterialDesc& desc);

// Unpolarised Fresnel reflectance of a conductor with complex index n + ik, per channel.
Rgb fresnelConductor(double cos_theta_i, const Rgb& n, const Rgb& k);
void metalIndex(const std::string& metal, Rgb& n, Rgb& k);  // throws OptionError for unknown metals

}  // namespace leo::render
