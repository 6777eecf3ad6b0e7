#include "leo/sim/truth/labels_csv.h"

#include <gtest/gtest.h>

#include "leo/core/error.h"
#include "leo/sim/robot/trajectory_spec.h"
#include "temp_dir.h"

namespace leo::sim {
namespace {
using leo::testing::TempDir;

TEST(LabelsCsv, RoundTripsExactly) {
  TempDir dir;
  const render::CameraModel cam(render::davis346WithLens("4.5mm"));
  std::vector<LabelRow> rows;
  for (int i = 0; i < 50; ++i)
    rows.push_back({i * 0.0123, computeRingTruth(cam, ringPoseInCamera({0.01 * i - 0.2, 0.003 * i, 0.5 + 0.01 * i}, 0.02 * i, -0.01 * i),
                                                 DockingPortGeometry{})});
  writeLabelsCsv(dir.path() / "labels.csv", rows);
  const auto back = readLabelsCsv(dir.path() / "labels.csv");
  ASSERT_EQ(back.size(), rows.size());
  for (size_t i = 0; i < rows.size(); ++i) {
    const RingTruth &a = rows[i].truth, &b = back[i].truth;
    EXPECT_EQ(rows[i].t_s, back[i].t_s);
    EXPECT_EQ(a.visible, b.visible);
    EXPECT_EQ(a.fraction_in_image, b.fraction_in_image);
    EXPECT_EQ(a.ellipse.centre_px, b.ellipse.centre_px);
    EXPECT_EQ(a.ellipse.semi_major_px, b.ellipse.semi_major_px);
    EXPECT_NEAR(a.ellipse.angle_rad, b.ellipse.angle_rad, 1e-15);
    EXPECT_EQ(a.centre_px, b.centre_px);
    EXPECT_EQ(a.cam_from_ring.translation(), b.cam_from_ring.translation());
    EXPECT_LT((a.cam_from_ring.linear() - b.cam_from_ring.linear()).norm(), 1e-15);
  }
}

TEST(LabelsCsv, MalformedFilesNameTheLine) {
  TempDir dir;
  const render::CameraModel cam(render::davis346WithLens("4.5mm"));
  writeLabelsCsv(dir.path() / "good.csv", {{0.0, computeRingTruth(cam, ringPoseInCamera({0, 0, 0.6}, 0, 0), DockingPortGeometry{})}});
  const std::string good = leo::testing::readFile(dir.path() / "good.csv");
  const std::string header = good.substr(0, good.find('\n') + 1);
  dir.write("short.csv", header + "0.5,1,1\n");
  try {
    readLabelsCsv(dir.path() / "short.csv");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), (dir.path() / "short.csv").string() + ":2: expected 21 columns, got 3");
  }
  dir.write("text.csv", header + "0.5,yes\n");
  try {
    readLabelsCsv(dir.path() / "text.csv");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), (dir.path() / "text.csv").string() + ":2: column 2: expected a number, got 'yes'");
  }
  dir.write("noheader.csv", "1,2,3\n");
  EXPECT_THROW(readLabelsCsv(dir.path() / "noheader.csv"), InputError);
  EXPECT_THROW(readLabelsCsv(dir.path() / "absent.csv"), InputError);
}

}  // namespace
}  // namespace leo::sim
