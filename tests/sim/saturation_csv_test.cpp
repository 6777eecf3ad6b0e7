#include "leo/sim/run/saturation_csv.h"

#include <gtest/gtest.h>

#include <fstream>

#include "option_error.h"
#include "temp_dir.h"

namespace leo::sim {
namespace {
using leo::testing::TempDir;

std::string errorReading(const std::filesystem::path& file) {
  return leo::testing::inputErrorOf([&] { readSaturationCsv(file); });
}

TEST(SaturationCsv, RoundTripsExactlyWithTheMockUpAndTheRingOutOfView) {
  TempDir dir;
  std::vector<SaturationRow> rows;
  for (std::uint64_t k = 0; k < 20; ++k) {
    SaturationRow r{
        k, 0.05 * static_cast<double>(k), 0.05 * static_cast<double>(k) + 0.0005, 100.0 / 3.0 * (k % 4), std::nullopt, 0, std::nullopt, 0};
    if (k % 3 != 0) r.roi_saturated_percent = 0.1 * static_cast<double>(k) + 1e-13, r.roi_pixels = 1000 + k;
    if (k % 5 != 0) r.ring_saturated_percent = 7.0 / static_cast<double>(k + 1), r.ring_pixels = 100 + k;
    rows.push_back(r);
  }
  writeSaturationCsv(dir.path() / "saturation.csv", rows);
  const auto back = readSaturationCsv(dir.path() / "saturation.csv");
  ASSERT_EQ(back.size(), rows.size());
  for (size_t k = 0; k < rows.size(); ++k) {
    EXPECT_EQ(back[k].frame, rows[k].frame);
    EXPECT_EQ(back[k].t_start_s, rows[k].t_start_s);
    EXPECT_EQ(back[k].t_end_s, rows[k].t_end_s);
    EXPECT_EQ(back[k].saturated_percent, rows[k].saturated_percent);
    EXPECT_EQ(back[k].roi_saturated_percent, rows[k].roi_saturated_percent);
    EXPECT_EQ(back[k].roi_pixels, rows[k].roi_pixels);
    EXPECT_EQ(back[k].ring_saturated_percent, rows[k].ring_saturated_percent);
    EXPECT_EQ(back[k].ring_pixels, rows[k].ring_pixels);
  }
}

TEST(SaturationCsv, AFileFromBeforeTheRingsColumnsReadsWithTheRingUnknown) {
  TempDir dir;
  std::ofstream(dir.path() / "old.csv") << "frame,t_start_s,t_end_s,saturated_percent,roi_saturated_percent,roi_pixels\n"
                                        << "0,0,0.0005,9.5,63.25,14132\n"
                                        << "1,0.05,0.0505,2,,0\n";
  const auto rows = readSaturationCsv(dir.path() / "old.csv");
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].roi_saturated_percent, 63.25);
  EXPECT_EQ(rows[0].roi_pixels, 14132u);
  EXPECT_FALSE(rows[1].roi_saturated_percent);
  for (const auto& r : rows) {
    EXPECT_FALSE(r.ring_saturated_percent);
    EXPECT_EQ(r.ring_pixels, 0u);
  }
}

TEST(SaturationCsv, MalformedFilesNameTheLine) {
  TempDir dir;
  std::ofstream(dir.path() / "header.csv") << "frame,saturated\n0,1\n";
  EXPECT_NE(errorReading(dir.path() / "header.csv").find("header.csv:1: expected the header 'frame,t_start_s"), std::string::npos);
  std::ofstream(dir.path() / "short.csv") << "frame,t_start_s,t_end_s,saturated_percent,roi_saturated_percent,roi_pixels,"
                                             "ring_saturated_percent,ring_pixels\n0,0,0.0005,9.5,63.25,14132,1,2\n1,0,0.1,2\n";
  EXPECT_NE(errorReading(dir.path() / "short.csv").find("short.csv:3: expected 8 columns"), std::string::npos);
  std::ofstream(dir.path() / "word.csv") << "frame,t_start_s,t_end_s,saturated_percent,roi_saturated_percent,roi_pixels,"
                                            "ring_saturated_percent,ring_pixels\n0,0,0.0005,lots,63.25,14132,1,2\n";
  EXPECT_NE(errorReading(dir.path() / "word.csv").find("word.csv:2"), std::string::npos);
  EXPECT_NE(errorReading(dir.path() / "missing.csv").find("missing.csv: cannot open saturation file"), std::string::npos);
}

TEST(SaturationCsv, ASummaryIsOverTheFramesWhereTheColumnIsKnown) {
  std::vector<SaturationRow> rows(4);
  rows[0].ring_saturated_percent = 10.0, rows[2].ring_saturated_percent = 30.0, rows[3].ring_saturated_percent = 20.0;
  const auto ring = summariseSaturation(rows, &SaturationRow::ring_saturated_percent);
  ASSERT_TRUE(ring);
  EXPECT_EQ(ring->frames, 3u);
  EXPECT_DOUBLE_EQ(ring->mean_percent, 20.0);
  EXPECT_EQ(ring->max_percent, 30.0);
  EXPECT_FALSE(summariseSaturation(rows, &SaturationRow::roi_saturated_percent));
}

}  // namespace
}  // namespace leo::sim
