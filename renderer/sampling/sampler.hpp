#pragma once
// Per-pixel sample stream: 2D points of one pixel's sample `index`, one Owen-scrambled Sobol'
// pair per dimension pair. A pure function of (seed, curve, epoch, pixel, sample index, dimension).
#include <cstdint>

#include "renderer/sampling/hash.hpp"
#include "renderer/sampling/sample_key.hpp"
#include "renderer/sampling/sobol.hpp"

namespace glint::render {

struct Sample2 {
  double x, y;  ///< in [0,1)
};

class PixelSampler {
 public:
  /// Key of one pixel of one epoch of one curve; sample() then needs only the sample index
  /// and dimension. Curve 0 hashes exactly as before curves existed (same bits for one curve).
  static std::uint64_t pixel_key(std::uint64_t seed, SampleKey key, std::uint64_t pixel) {
    std::uint64_t s = mix64(seed);
    if (key.curve != 0) s = hash_combine(s, key.curve);
    return hash_combine(hash_combine(s, key.epoch), pixel);
  }

  PixelSampler(std::uint64_t pixel_key, std::uint32_t sample_index)
      : key_(pixel_key), rev_index_(reverse_bits32(sample_index)) {}

  /// The 2D point of dimension pair `pair` (0 = position in the pixel, then per bounce).
  Sample2 get2d(std::uint32_t pair) const {
    // one 64-bit mix gives the index-shuffle and x seeds; a multiply-xorshift gives y's
    const std::uint64_t h = mix64(key_ ^ (0x9e3779b97f4a7c15ull * (pair + 1)));
    const auto shuffle_seed = static_cast<std::uint32_t>(h);
    const auto sx = static_cast<std::uint32_t>(h >> 32);
    const std::uint64_t h2 = h * 0xd1342543de82ef95ull;
    const auto sy = static_cast<std::uint32_t>(h2 >> 32 ^ h2);
    // shuffled index: nested_uniform_scramble(index) with the index's reversal done once
    const std::uint32_t i = reverse_bits32(laine_karras_permutation(rev_index_, shuffle_seed));
    // nested_uniform_scramble(sobol_dim0(i)) = reverse(LK(reverse(reverse(i)))): two reversals cancel;
    // nested_uniform_scramble(sobol_dim1(i)) = reverse(LK(sobol_dim1_reversed(i))) likewise
    const std::uint32_t x = reverse_bits32(laine_karras_permutation(i, sx));
    const std::uint32_t y = reverse_bits32(laine_karras_permutation(sobol_dim1_reversed(i), sy));
    return {x * kTwoPowMinus32, y * kTwoPowMinus32};
  }

 private:
  std::uint64_t key_;
  std::uint32_t rev_index_;  ///< reverse_bits32(sample index)
};

}  // namespace glint::render
