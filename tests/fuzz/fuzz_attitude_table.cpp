// libFuzzer target: the tabulated attitude CSV reader and SLERP evaluation over its span.
#include <cstdint>

#include "dynamics/attitude/attitude_source.hpp"
#include "dynamics/core/error.hpp"
#include "fuzz_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = glint::fuzz::write_input(data, size, "attitude.csv");
  try {
    auto table = glint::TabulatedSource::load_csv(path);
    const double span = table->last_epoch() - table->first_epoch();
    for (double f : {0.0, 0.37, 1.0}) table->at(table->first_epoch() + f * span);
  } catch (const glint::InputError&) {
  } catch (const glint::ComputeError&) {
  }
  return 0;
}
