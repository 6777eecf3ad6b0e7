// The shipped sensor files as users load them: the ideal DAVIS 346 is noiseless, the shipped one
// is the one its characterisation measures.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "leo/core/rng.h"
#include "leo/detect/background_activity_filter.h"
#include "leo/eventcam/dvs.h"
#include "leo/eventcam/dvs_characterisation.h"
#include "leo/sim/config/config_reader.h"
#include "leo/sim/config/scenario.h"
#include "leo/sim/studies/sensor_characterisation.h"
#include "temp_dir.h"

namespace leo::sim {
namespace {

std::filesystem::path source(const char* path) { return std::filesystem::path(LEOSIM_SOURCE_DIR) / path; }

// A still bench: a fixed scene of every brightness from the dark to a glint, for three seconds.
TEST(ShippedSensors, AStillBenchGivesTheIdealSensorNoEvents) {
  eventcam::DvsOptions o = loadScenario(source("configs/sensors/davis346_ideal.yaml")).dvs;
  o.width = 96, o.height = 64;
  eventcam::DvsEmulator dvs(o);
  std::vector<float> scene(static_cast<std::size_t>(o.width * o.height));
  RandomSequence rng(7, RngStream::kDvsNoise, 0);
  for (float& lux : scene) lux = static_cast<float>(std::pow(10.0, -3.0 + 8.0 * rng.uniform()));  // 1 mlx to 100 klx
  std::size_t events = 0;
  for (int k = 0; k <= 300; ++k) {
    dvs.addFrame(scene, k * 10'000'000LL);
    events += dvs.takeEvents().size();
  }
  EXPECT_EQ(events, 0u);
  for (const double lux : {0.01, 1.0, 100.0, 10000.0}) EXPECT_EQ(eventcam::measureBackgroundActivity(o, lux, {}).events, 0u) << lux;
}

// The shipped camera, characterised, is the measured one it cites (configs/sensors/davis346_measured.csv):
// background activity in low light within ±30 %, the leak within ±30 %, the step latency at the cited
// light within ±20 %.
TEST(ShippedSensors, TheShippedCameraMeasuresAsTheOneItCites) {
  const eventcam::DvsOptions o = loadScenario(source("configs/sensors/davis346.yaml")).dvs;
  auto cited = [](const std::string& quantity) {
    for (const auto& p : readPublishedPoints(source("configs/sensors/davis346_measured.csv")))
      if (p.quantity == quantity) return p;
    ADD_FAILURE() << "no published " << quantity;
    return PublishedPoint{};
  };
  const PublishedPoint ba = cited("background_activity_hz"), leak = cited("leak_rate_hz"), latency = cited("latency_s");
  eventcam::StillLight still;
  still.duration_s = 20.0;
  EXPECT_NEAR(eventcam::measureBackgroundActivity(o, ba.illuminance_lux, still).rateHz() / ba.value, 1.0, 0.3);
  const eventcam::BackgroundActivity bright = eventcam::measureBackgroundActivity(o, leak.illuminance_lux, still);
  EXPECT_NEAR(static_cast<double>(bright.leak_events) / bright.pixel_seconds / leak.value, 1.0, 0.3);
  EXPECT_NEAR(eventcam::measureStep(o, latency.illuminance_lux, SensorCharacterisationOptions{}.step_contrast, {}).median_s / latency.value,
              1.0, 0.2);
}

// A sensor file written before the photodiode's keys keeps its meaning: the lux keys are read as the
// photocurrents those illuminances make, with a warning naming the new key.
TEST(ShippedSensors, OldIlluminanceKeysReadAsTheirPhotocurrents) {
  const leo::testing::TempDir dir;
  const auto file = dir.write("old.yaml", "extends: " + source("configs/sensors/davis346.yaml").string() +
                                              "\nsensor:\n  dvs:\n    dark_illuminance_lux: 0.1\n    reference_illuminance_lux: 500\n");
  const eventcam::DvsOptions o = loadScenario(file).dvs;
  EXPECT_NEAR(o.darkIlluminanceLux(), 0.1, 1e-12);
  EXPECT_NEAR(o.referenceIlluminanceLux(), 500.0, 1e-9);
  EXPECT_NEAR(o.dark_current_fa, 0.1 * o.photocurrentPerLux_fa(), 1e-12);
  int warned = 0;
  for (const auto& w : configWarningsGiven())
    warned += w.find("old.yaml") != std::string::npos && (w.find("write dark_current_fa instead") != std::string::npos ||
                                                          w.find("write reference_photocurrent_fa instead") != std::string::npos);
  EXPECT_EQ(warned, 2);
}

// 1 lx at 555 nm on 75.3 µm² at QE 0.3: 4.09e15 photons/(s·m²) × 75.3e-12 m² × 0.3 × e.
TEST(ShippedSensors, APhotodiodeOfTheShippedSizeMakesItsPhotocurrent) {
  const eventcam::DvsOptions o = loadScenario(source("configs/sensors/davis346.yaml")).dvs;
  EXPECT_NEAR(o.photocurrentPerLux_fa(), 4.0905e15 * 75.295e-12 * 0.3 * 1.602176634e-19 / 1e-15, 0.002);
}

// The README's detector settings as users load them: the bench filters the measured camera's
// background activity before the windows (5 ms, one neighbour), and the near-noiseless sensor files,
// extended last for the committed model's original results, turn the filter off again.
TEST(ShippedSensors, TheBenchFiltersBackgroundActivityAndTheQuietSensorsDoNot) {
  const detect::BackgroundActivityFilterOptions shipped = loadScenario(source("configs/scenarios/default.yaml")).detection.noise_filter;
  EXPECT_TRUE(shipped.enabled);
  EXPECT_EQ(shipped.correlation_s, 0.005);
  EXPECT_EQ(shipped.min_neighbours, 1);
  leo::testing::TempDir dir;
  for (const char* quiet : {"davis346_v2e_defaults.yaml", "davis346_ideal.yaml"}) {
    const std::string yaml =
        "extends: [" + source("configs/scenarios/default.yaml").string() + ", " + (source("configs/sensors") / quiet).string() + "]\n";
    EXPECT_FALSE(loadScenario(dir.write("s.yaml", yaml)).detection.noise_filter.enabled) << quiet;
  }
}

}  // namespace
}  // namespace leo::sim
