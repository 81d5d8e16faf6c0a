// libFuzzer target: the light-curve CSV reader behind `glint plot` (header, cells, flags, CRLF).
#include <cstdint>

#include "dynamics/core/error.hpp"
#include "fuzz_file.hpp"
#include "server/output/read_lightcurve.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = glint::fuzz::write_input(data, size, "lightcurve.csv");
  try {
    glint::server::read_plot_series_csv(path);
  } catch (const glint::InputError&) {
  }
  return 0;
}
