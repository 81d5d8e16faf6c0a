#pragma once
// Which light curve and which epoch a render belongs to: the part of the random-number key
// that the caller chooses (the seed comes from the settings, pixel and sample from the engine).
// Every random number is a pure function of (seed, curve, epoch, pixel, sample, dimension).
#include <cstdint>

namespace glint::render {

struct SampleKey {
  std::uint64_t curve = 0;  ///< light curve within a run of many (a survey); 0 for a single curve
  std::uint64_t epoch = 0;  ///< render index within the curve (the pipeline's epoch × sub-sample)

  constexpr SampleKey() = default;
  constexpr SampleKey(std::uint64_t curve_index, std::uint64_t epoch_index) : curve(curve_index), epoch(epoch_index) {}
  /// Epoch `epoch_index` of curve 0, so single-curve callers (glint render, tests) pass an index.
  constexpr SampleKey(std::uint64_t epoch_index) : epoch(epoch_index) {}  // NOLINT(google-explicit-constructor)
};

}  // namespace glint::render
