// libFuzzer target: the JPL SPK (DAF) kernel reader: records, summaries, segment bounds.
#include <cstdint>

#include "dynamics/core/error.hpp"
#include "dynamics/ephemeris/spk.hpp"
#include "fuzz_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = glint::fuzz::write_input(data, size, "kernel.bsp");
  try {
    glint::SpkKernel k(path);
    for (const auto& seg : k.segments()) {  // evaluate each segment inside and at its bounds
      if (!(seg.end_et_s >= seg.start_et_s)) continue;
      for (double f : {0.0, 0.5, 1.0}) k.position_m(seg.target, seg.center, seg.start_et_s + f * (seg.end_et_s - seg.start_et_s));
    }
  } catch (const glint::InputError&) {
  } catch (const glint::ComputeError&) {
  }
  return 0;
}
