// libFuzzer target: the EOP table reader (`mjd ut1_minus_utc_s [xp yp]` lines) and lookups.
#include <cstdint>

#include "dynamics/core/error.hpp"
#include "dynamics/time/time_scales.hpp"
#include "fuzz_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = glint::fuzz::write_input(data, size, "eop.txt");
  try {
    glint::EopTable::from_file(path);
  } catch (const glint::InputError&) {
  } catch (const glint::ComputeError&) {
  }
  return 0;
}
