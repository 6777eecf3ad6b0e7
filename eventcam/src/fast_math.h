#pragma once
// Branch-free log in double and single precision and exp in single, written so that a loop calling
// them vectorises (glibc's scalar exp/log stop GCC from vectorising the DVS quiet-pixel loop, and its
// vector variants, libmvec, are only declared to the compiler under -ffast-math, which would also
// loosen the rest of the emulator). The fast path works in float; the double log serves
// photoreceptorLog, which the adaptive render sampler calls. Each is within 2 ulp of the correctly
// rounded result on its domain (tested).
#include <cstdint>
#include <cstring>

namespace leo::eventcam::fast_math {

// The same bits as another type of the same size (C++20's std::bit_cast).
template <typename To, typename From>
[[gnu::always_inline]] inline To bitCast(From v) {
  static_assert(sizeof(To) == sizeof(From));
  To b;
  std::memcpy(&b, &v, sizeof b);
  return b;
}

// The IEEE layout of each precision, for the range reductions below.
template <typename Real>
struct Layout;
template <>
struct Layout<double> {
  using Bits = std::uint64_t;
  static constexpr int kMantissaBits = 52, kBias = 1023;
  static constexpr Bits kMantissaMask = 0x000FFFFFFFFFFFFFu, kOne = 0x3FF0000000000000u, kShifterBits = 0x4330000000000000u;
  static constexpr double kShifter = 4503599627370496.0;  // 2^52
};
template <>
struct Layout<float> {
  using Bits = std::uint32_t;
  static constexpr int kMantissaBits = 23, kBias = 127;
  static constexpr Bits kMantissaMask = 0x007FFFFFu, kOne = 0x3F800000u, kShifterBits = 0x4B000000u;
  static constexpr float kShifter = 8388608.0f;  // 2^23
};

// x = 2^k m with m in [√½, √2), for positive normal x. The biased exponent becomes a floating-point
// number without an integer conversion (none for int64 in AVX2): 2^p + e, minus 2^p. m > √2 moves to
// m/2 and k + 1 by arithmetic on the comparison (a select here keeps GCC 12 from vectorising a loop).
template <typename Real>
[[gnu::always_inline]] inline void splitExponent(Real x, Real& m, Real& k) {
  using L = Layout<Real>;
  const auto b = bitCast<typename L::Bits>(x);
  m = bitCast<Real>((b & L::kMantissaMask) | L::kOne);  // in [1, 2)
  k = bitCast<Real>((b >> L::kMantissaBits) | L::kShifterBits) - L::kShifter - Real(L::kBias);
  const auto high = static_cast<Real>(m > Real(1.4142135623730951));
  m *= Real(1) - Real(0.5) * high;
  k += high;
}

// ln x for positive normal x: x = 2^k m with m in [√½, √2), ln m = 2 atanh(s) with s = (m-1)/(m+1),
// |s| <= 0.1716, by its series to s^19 (remainder < 1e-16 relative).
[[gnu::always_inline]] inline double log(double x) {
  constexpr double kLn2Hi = 6.93147180369123816490e-01, kLn2Lo = 1.90821492927058770002e-10;
  double m, k;
  splitExponent(x, m, k);
  const double s = (m - 1.0) / (m + 1.0), z = s * s;
  // 1/3 + z/5 + ... + z^8/19 by Estrin's scheme (4 multiply-adds deep instead of 9).
  const double z2 = z * z, z4 = z2 * z2, z8 = z4 * z4;
  const double q01 = 1.0 / 3.0 + z * (1.0 / 5.0), q23 = 1.0 / 7.0 + z * (1.0 / 9.0);
  const double q45 = 1.0 / 11.0 + z * (1.0 / 13.0), q67 = 1.0 / 15.0 + z * (1.0 / 17.0);
  const double q0_3 = q01 + z2 * q23, q4_7 = q45 + z2 * q67;
  const double p = (q0_3 + z4 * q4_7) + z8 * (1.0 / 19.0);
  const double ln_m = 2.0 * s + 2.0 * s * z * p;
  return k * kLn2Hi + (ln_m + k * kLn2Lo);
}

// The same two in single precision, for the fast path's 16-lane loops: e^x for x in [-87, 88] with
// e^r to r^7 (remainder < 6e-9 relative), ln x for positive normal x with the atanh series to s^9
// (remainder < 3e-9 relative); ln 2's high part has 16 significant bits, so k · ln2_hi is exact.
[[gnu::always_inline]] inline float exp(float x) {
  constexpr float kShifter = 12582912.0f;  // 1.5 · 2^23
  constexpr float kLn2Hi = 0.693145752f, kLn2Lo = 1.42860677e-6f;
  const float t = x * 1.44269504f + kShifter;
  const float n = t - kShifter;
  const float r = (x - n * kLn2Hi) - n * kLn2Lo;
  const float r2 = r * r, r4 = r2 * r2;
  const float p01 = 1.0f + r, p23 = 0.5f + r * (1.0f / 6.0f), p45 = 1.0f / 24.0f + r * (1.0f / 120.0f);
  const float p67 = 1.0f / 720.0f + r * (1.0f / 5040.0f);
  const float p = (p01 + r2 * p23) + r4 * (p45 + r2 * p67);
  return p * bitCast<float>((bitCast<std::uint32_t>(t) + 127u) << 23);
}

[[gnu::always_inline]] inline float log(float x) {
  constexpr float kLn2Hi = 0.693145752f, kLn2Lo = 1.42860677e-6f;
  float m, k;
  splitExponent(x, m, k);
  const float s = (m - 1.0f) / (m + 1.0f), z = s * s;
  const float p = (1.0f / 3.0f + z * (1.0f / 5.0f)) + z * z * (1.0f / 7.0f + z * (1.0f / 9.0f));
  return k * kLn2Hi + ((2.0f * s + 2.0f * s * z * p) + k * kLn2Lo);
}

}  // namespace leo::eventcam::fast_math
