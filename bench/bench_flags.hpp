#pragma once
// Benchmark command lines: numbers are parsed strictly (a bad one names its flag instead of
// aborting in std::stoi or silently reading 0 from atoi), and guarded_main() turns any
// exception (a bad flag, a render setting out of range) into a message and exit 2.
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <stdexcept>
#include <string>

namespace glint::bench {

/// `text` as an integer, or std::invalid_argument naming `flag`.
inline int int_flag(const std::string& flag, const std::string& text) {
  char* end = nullptr;
  errno = 0;
  const long v = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || errno != 0 || v < -2147483647L || v > 2147483647L)
    throw std::invalid_argument(flag + ": expected an integer, got '" + text + "'");
  return static_cast<int>(v);
}

/// `text` as a real number, or std::invalid_argument naming `flag`.
inline double real_flag(const std::string& flag, const std::string& text) {
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || errno != 0) throw std::invalid_argument(flag + ": expected a number, got '" + text + "'");
  return v;
}

/// run(), with any exception reported as "PROG: what" and exit status 2.
template <class Run>
int guarded_main(const char* prog, Run&& run) {
  try {
    return run();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", prog, e.what());
    return 2;
  }
}

}  // namespace glint::bench
