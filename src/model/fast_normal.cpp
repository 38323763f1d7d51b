// Ziggurat tables and the slow path (fast_normal.hpp).
#include "crossplan/model/fast_normal.hpp"

namespace crossplan::model {
namespace {

constexpr double kR = 3.442619855899;       // start of the tail
constexpr double kV = 9.91256303526217e-3;  // area of each layer
constexpr double kM = 2147483648.0;         // 2^31

}  // namespace

const FastNormal& FastNormal::instance() {
  static const FastNormal tables;
  return tables;
}

FastNormal::FastNormal() {
  double d = kR;
  double t = d;
  const double q = kV / std::exp(-0.5 * d * d);
  k_[0] = static_cast<std::uint32_t>((d / q) * kM);
  k_[1] = 0;
  w_[0] = q / kM;
  w_[127] = d / kM;
  f_[0] = 1.0;
  f_[127] = std::exp(-0.5 * d * d);
  for (int i = 126; i >= 1; --i) {
    d = std::sqrt(-2.0 * std::log(kV / d + std::exp(-0.5 * d * d)));
    k_[static_cast<std::size_t>(i + 1)] = static_cast<std::uint32_t>((d / t) * kM);
    t = d;
    f_[static_cast<std::size_t>(i)] = std::exp(-0.5 * d * d);
    w_[static_cast<std::size_t>(i)] = d / kM;
  }
}

double FastNormal::slow(core::Rng& rng, std::int32_t hz, std::uint32_t iz) const {
  for (;;) {
    const double x = static_cast<double>(hz) * w_[iz];
    if (iz == 0) {
      // The tail beyond r (Marsaglia's exact method).
      double tx = 0.0;
      double ty = 0.0;
      do {
        tx = -std::log(1.0 - rng.uniform()) / kR;
        ty = -std::log(1.0 - rng.uniform());
      } while (ty + ty < tx * tx);
      return hz > 0 ? kR + tx : -kR - tx;
    }
    if (f_[iz] + rng.uniform() * (f_[iz - 1] - f_[iz]) < std::exp(-0.5 * x * x)) {
      return x;
    }
    const std::uint64_t bits = rng.next();
    hz = static_cast<std::int32_t>(static_cast<std::uint32_t>(bits >> 32));
    iz = static_cast<std::uint32_t>(bits) & 127u;
    const std::uint32_t magnitude =
        hz < 0 ? static_cast<std::uint32_t>(-(static_cast<std::int64_t>(hz)))
               : static_cast<std::uint32_t>(hz);
    if (magnitude < k_[iz]) {
      return static_cast<double>(hz) * w_[iz];
    }
  }
}

}  // namespace crossplan::model
