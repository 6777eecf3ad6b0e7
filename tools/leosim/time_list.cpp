#include "time_list.h"

#include <cmath>
#include <cstdlib>
#include <sstream>

#include <fmt/format.h>

#include "leo/core/error.h"
#include "leo/core/time.h"

namespace leo::cli {
namespace {

double parseNumber(const std::string& flag, const std::string& text, const std::string& item) {
  char* end = nullptr;
  const double v = std::strtod(item.c_str(), &end);
  if (item.empty() || *end != '\0' || !std::isfinite(v))
    throw InputError(flag + ": expected START:STOP:STEP or a comma-separated list of times in seconds, got '" + text + "'");
  return v;
}
}  // namespace

std::vector<double> parseTimeList(const std::string& flag, const std::string& text) {
  std::vector<std::string> parts;
  const char sep = text.find(':') != std::string::npos ? ':' : ',';
  std::stringstream ss(text);
  for (std::string item; std::getline(ss, item, sep);) parts.push_back(item);
  std::vector<double> values;
  for (const auto& p : parts) values.push_back(parseNumber(flag, text, p));
  if (sep == ',') {
    if (values.empty()) parseNumber(flag, text, "");
    return values;
  }
  if (values.size() != 3 || !(values[2] > 0.0) || values[1] < values[0])
    throw InputError(flag + ": expected START:STOP:STEP with STOP >= START and STEP > 0, got '" + text + "'");
  const auto n = static_cast<long>(wholeSteps((values[1] - values[0]) / values[2]));
  if (n > 10'000'000) throw InputError(flag + ": more than 10^7 times in '" + text + "'");
  std::vector<double> times;
  for (long i = 0; i <= n; ++i) times.push_back(values[0] + static_cast<double>(i) * values[2]);
  return times;
}

std::vector<double> timesAtRate(double start_s, double end_s, double rate_hz) {
  if (!(rate_hz > 0.0) || !std::isfinite(rate_hz))
    throw InputError("--rate-hz: expected a finite number > 0, got " + fmt::format("{:g}", rate_hz));
  const double count = wholeSteps((end_s - start_s) * rate_hz);
  if (count > 10'000'000)
    throw InputError(fmt::format("--rate-hz: {:g} Hz over {:g} s is {:.3g} times, more than 10^7 (a lower rate, or --times for a part)",
                                 rate_hz, end_s - start_s, count + 1));
  std::vector<double> times;
  const auto n = static_cast<long>(count);
  for (long i = 0; i <= n; ++i) times.push_back(start_s + static_cast<double>(i) / rate_hz);
  return times;
}

}  // namespace leo::cli
