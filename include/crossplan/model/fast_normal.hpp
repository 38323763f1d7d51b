#pragma once
// Standard normal variates for the planner's hot loop: the ziggurat method of Marsaglia & Tsang
// (2000, 128 layers), drawing its bits from core::Rng. Exact N(0, 1) (rejection on the layer
// edges and an exact tail beyond r = 3.4426), about 4x faster than core::Rng::normal() because
// ~99% of draws need one 64-bit word, a table lookup and a multiply.

#include <array>
#include <cmath>
#include <cstdint>

#include "crossplan/core/rng.hpp"

namespace crossplan::model {

class FastNormal {
 public:
  // The tables (built once, shared, immutable).
  static const FastNormal& instance();

  double operator()(core::Rng& rng) const {
    const std::uint64_t bits = rng.next();
    const auto hz = static_cast<std::int32_t>(static_cast<std::uint32_t>(bits >> 32));
    const std::uint32_t iz = static_cast<std::uint32_t>(bits) & 127u;
    const std::uint32_t magnitude =
        hz < 0 ? static_cast<std::uint32_t>(-(static_cast<std::int64_t>(hz)))
               : static_cast<std::uint32_t>(hz);
    if (magnitude < k_[iz]) {
      return static_cast<double>(hz) * w_[iz];
    }
    return slow(rng, hz, iz);
  }

 private:
  FastNormal();
  double slow(core::Rng& rng, std::int32_t hz, std::uint32_t iz) const;

  std::array<std::uint32_t, 128> k_{};
  std::array<double, 128> w_{};
  std::array<double, 128> f_{};
};

}  // namespace crossplan::model
