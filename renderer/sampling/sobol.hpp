#pragma once
// Owen-scrambled, shuffled 2D Sobol' points (Burley 2020, "Practical Hash-based Owen
// Scrambling"). Each pair of dimensions is an independently scrambled and index-shuffled
// copy of the first two Sobol' dimensions ("padding"), which keeps the 2D stratification
// of every pair at any power-of-two prefix without a large direction-number table.
#include <cstdint>

namespace glint::render {

// The bits within each byte swapped in three steps, the bytes by one bswap (x86 has no bit
// reversal; the sampler reverses four words per 2D point).
inline std::uint32_t reverse_bits32(std::uint32_t x) {
  x = ((x >> 1) & 0x55555555u) | ((x & 0x55555555u) << 1);
  x = ((x >> 2) & 0x33333333u) | ((x & 0x33333333u) << 2);
  x = ((x >> 4) & 0x0f0f0f0fu) | ((x & 0x0f0f0f0fu) << 4);
  return __builtin_bswap32(x);
}

/// Laine–Karras style hash permutation: bit k of the result depends only on bits <= k.
inline std::uint32_t laine_karras_permutation(std::uint32_t x, std::uint32_t seed) {
  x += seed;
  x ^= x * 0x6c50b47cu;
  x ^= x * 0xb82f1e52u;
  x ^= x * 0xc7afe638u;
  x ^= x * 0x8d22f6e6u;
  return x;
}

/// Nested uniform (Owen) scramble of a 32-bit fixed-point value in [0,1).
inline std::uint32_t nested_uniform_scramble(std::uint32_t x, std::uint32_t seed) {
  return reverse_bits32(laine_karras_permutation(reverse_bits32(x), seed));
}

/// Sobol' dimension 0 (van der Corput in base 2), 32-bit fixed point.
inline std::uint32_t sobol_dim0(std::uint32_t index) { return reverse_bits32(index); }

/// Sobol' dimension 1 (reference form; the sampler uses sobol_dim1_reversed): generator matrix with v_1 = 2^31, v_k = v_{k-1} ^ (v_{k-1} >> 1)
/// (primitive polynomial x + 1).
inline std::uint32_t sobol_dim1(std::uint32_t index) {
  std::uint32_t result = 0, v = 0x80000000u;
  for (; index; index >>= 1, v ^= v >> 1)
    if (index & 1u) result ^= v;
  return result;
}

/// Sobol' dimension 1 with its bits reversed, in five butterfly steps instead of a loop over
/// the index bits. The generator matrix is Pascal's triangle mod 2: bit q of the reversed
/// value is the XOR of index bits k with C(k, q) odd, i.e. (Lucas) with q ⊆ k as bit sets: a
/// superset-XOR transform. Equals reverse_bits32(sobol_dim1(index)) (tests check it).
inline std::uint32_t sobol_dim1_reversed(std::uint32_t x) {
  x ^= (x >> 1) & 0x55555555u;
  x ^= (x >> 2) & 0x33333333u;
  x ^= (x >> 4) & 0x0f0f0f0fu;
  x ^= (x >> 8) & 0x00ff00ffu;
  x ^= (x >> 16) & 0x0000ffffu;
  return x;
}

constexpr double kTwoPowMinus32 = 1.0 / 4294967296.0;

}  // namespace glint::render
