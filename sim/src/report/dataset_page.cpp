// The page of a ring-filter dataset: what it holds per sequence and a gallery of its samples, each
// the event histogram with its ring (red) and marker (green) labels over it.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <opencv2/imgproc.hpp>

#include "leo/detect/training_set.h"
#include "leo/sim/report/html_report.h"
#include "leo/sim/report/report.h"
#include "leo/sim/report/report_images.h"

namespace leo::sim {
namespace fs = std::filesystem;
namespace {

constexpr std::size_t kGallerySamples = 24;

cv::Mat sampleImage(const detect::TrainingSample& s) {
  const size_t plane = static_cast<size_t>(s.width) * static_cast<size_t>(s.height);
  float peak = 0.0f;
  for (size_t i = 0; i < plane; ++i) peak = std::max(peak, s.histogram[i]);
  cv::Mat img(s.height, s.width, CV_8UC3);
  for (size_t i = 0; i < plane; ++i) {
    // log(1 + n) scaled by the window's peak, as the network sees its input.
    const auto v = static_cast<unsigned char>(
        peak > 0 ? 255.0 * std::log1p(static_cast<double>(s.histogram[i])) / std::log1p(static_cast<double>(peak)) : 0.0);
    cv::Vec3b px(v, v, v);
    if (!s.label.empty() && s.label[i]) px = cv::Vec3b(40, 40, 255);
    if (!s.marker_label.empty() && s.marker_label[i]) px = cv::Vec3b(40, 220, 40);
    img.at<cv::Vec3b>(static_cast<int>(i / static_cast<size_t>(s.width)), static_cast<int>(i % static_cast<size_t>(s.width))) = px;
  }
  return img;
}

}  // namespace

void writeDatasetPage(const fs::path& dir, const fs::path& out) {
  int width = 0, height = 0;
  const std::vector<detect::TrainingSampleInfo> infos = detect::readTrainingIndex(dir / "samples.csv", &width, &height);
  std::map<std::string, std::pair<std::size_t, std::size_t>> per_sequence;  // samples, with the ring visible
  std::vector<std::string> order;
  for (const auto& info : infos) {
    auto [it, added] = per_sequence.emplace(info.sequence, std::pair<std::size_t, std::size_t>{0, 0});
    if (added) order.push_back(info.sequence);
    ++it->second.first;
    if (info.truth.visible) ++it->second.second;
  }
  HtmlReport page("leosim dataset: " + dir.filename().string(),
                  fmt::format("{} samples of {} × {} px in {} sequences, from samples.csv.", infos.size(), width, height, order.size()));
  page.heading("Samples per sequence");
  ReportChart c{"dataset-sequences", "Samples per sequence"};
  c.kind = "bar", c.x_label = "sequence", c.y_label = "samples", c.x_categories = order;
  ReportSeries all{"samples"}, visible{"with the ring visible"};
  std::vector<std::vector<std::string>> rows;
  for (size_t k = 0; k < order.size(); ++k) {
    const auto& [n, v] = per_sequence[order[k]];
    all.x.push_back(static_cast<double>(k)), visible.x.push_back(static_cast<double>(k));
    all.y.emplace_back(static_cast<double>(n)), visible.y.emplace_back(static_cast<double>(v));
    rows.push_back({order[k], std::to_string(n), std::to_string(v)});
  }
  c.series = {all, visible};
  page.chart(std::move(c));
  page.table({"sequence", "samples", "ring visible"}, rows);
  page.heading("Gallery");
  page.paragraph("Evenly spread samples: the event histogram (log scale), the ring label in red and the markers' in green.");
  std::vector<GalleryImage> gallery;
  const std::size_t shown = std::min(kGallerySamples, infos.size());
  for (size_t k = 0; k < shown; ++k) {
    const size_t i = k * infos.size() / shown;
    const detect::TrainingSample s = detect::readTrainingSample(dir / infos[i].file, width, height);
    gallery.push_back({pngDataUri(sampleImage(s)), fmt::format("{} · {:.3f}–{:.3f} s{}", infos[i].file, infos[i].t_start_s,
                                                               infos[i].t_end_s, infos[i].truth.visible ? "" : " · no ring")});
  }
  page.gallery(gallery);
  page.write(out);
}

}  // namespace leo::sim
