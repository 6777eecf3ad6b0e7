#pragma once
// The calibrated pinhole camera with Brown–Conrady distortion, as OpenCV and every calibration tool
// write it. Camera frame: x right, y down, z forward (OpenCV). Pixel coordinates: (0, 0) is the
// centre of the top-left pixel, so pixel (i, j) covers [i - 0.5, i + 0.5) × [j - 0.5, j + 0.5).
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

namespace leo::render {

struct Distortion {
  double k1 = 0.0, k2 = 0.0, k3 = 0.0;  // radial
  double p1 = 0.0, p2 = 0.0;            // tangential
  bool isZero() const { return k1 == 0.0 && k2 == 0.0 && k3 == 0.0 && p1 == 0.0 && p2 == 0.0; }
  template <class Archive>
  void visit(Archive& a) {
    a("k1", k1, "radial (OpenCV's Brown–Conrady convention)");
    a("k2", k2, "radial");
    a("k3", k3, "radial");
    a("p1", p1, "tangential");
    a("p2", p2, "tangential");
  }
};

struct CameraIntrinsics {
  int width_px = 346;  // DAVIS 346 (libcaer davis.h)
  int height_px = 260;
  double pixel_pitch_m = 18.5e-6;
  double focal_length_mm = 4.5;
  std::optional<Eigen::Vector2d> principal_point_px;  // default: image centre
  Distortion distortion;
  // The DAVIS 346 kit's 4.5 mm C/CS lens is sold as f/1.4 (assumption: the paper does not state it).
  double f_number = 1.4;

  void check() const;  // throws OptionError naming the field
  template <class Archive>
  void visit(Archive& a) {
    a("width_px", width_px, "");
    a("height_px", height_px, "");
    a.scaled("pixel_pitch_um", pixel_pitch_m, 1e-6, "the sensor's pixels, DVS and APS alike");
    a("focal_length_mm", focal_length_mm, "from the lens preset unless given");
    a("f_number", f_number, "from the lens preset unless given");
    a("principal_point_px", principal_point_px, "`[cx, cy]`; absent: the image centre ((w-1)/2, (h-1)/2)");
    a.section("distortion", distortion, "Brown–Conrady");
  }
  double focalLengthPx() const { return focal_length_mm * 1e-3 / pixel_pitch_m; }
};

// The DAVIS 346 with one of iniVation's lenses: "4.5mm", "6mm", "12mm".
CameraIntrinsics davis346WithLens(const std::string& lens);
std::vector<std::string> lensPresetNames();

class CameraModel {
 public:
  explicit CameraModel(const CameraIntrinsics& intrinsics);

  const CameraIntrinsics& intrinsics() const { return intrinsics_; }
  int width() const { return intrinsics_.width_px; }
  int height() const { return intrinsics_.height_px; }
  double fx() const { return fx_; }
  double fy() const { return fy_; }
  Eigen::Vector2d principalPoint() const { return {cx_, cy_}; }
  Eigen::Matrix3d K() const;
  bool hasDistortion() const { return !intrinsics_.distortion.isZero(); }

  // Normalised image coordinates (x/z, y/z) ↔ distorted normalised coordinates.
  Eigen::Vector2d distort(const Eigen::Vector2d& xn) const;
  Eigen::Vector2d undistort(const Eigen::Vector2d& xd) const;  // Newton; < 1e-12 residual

  // Pixel of a camera-frame point (distortion applied). Undefined for z <= 0: see projectInFront.
  Eigen::Vector2d project(const Eigen::Vector3d& p_cam) const;
  std::optional<Eigen::Vector2d> projectInFront(const Eigen::Vector3d& p_cam) const;
  // The pixel the same point would have without distortion.
  Eigen::Vector2d projectPinhole(const Eigen::Vector3d& p_cam) const;
  // Unit direction (camera frame) of the ray that lands on a sub-pixel position.
  Eigen::Vector3d rayDirection(const Eigen::Vector2d& pixel) const;
  // The point at depth z_m (camera-frame z) seen at pixel.
  Eigen::Vector3d unproject(const Eigen::Vector2d& pixel, double z_m) const;
  // Distorted pixel → the pixel an ideal pinhole camera with the same K would see.
  Eigen::Vector2d undistortPixel(const Eigen::Vector2d& pixel) const;
  Eigen::Vector2d distortPixel(const Eigen::Vector2d& pinhole_pixel) const;

  bool inImage(const Eigen::Vector2d& pixel) const {
    return pixel.x() >= -0.5 && pixel.y() >= -0.5 && pixel.x() < width() - 0.5 && pixel.y() < height() - 0.5;
  }

 private:
  CameraIntrinsics intrinsics_;
  double fx_, fy_, cx_, cy_;
};

}  // namespace leo::render
