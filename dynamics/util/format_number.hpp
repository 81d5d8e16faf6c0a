#pragma once
// Numbers as text for labels, tables and metrics: printf's %g and %f without a buffer at
// every call site.
#include <cstdio>
#include <string>

namespace glint {

/// v with `significant` significant digits, %g style ("1.235e+04", "0.5").
inline std::string format_g(double v, int significant) {
  char b[64];
  std::snprintf(b, sizeof b, "%.*g", significant, v);
  return b;
}

/// v with `digits` digits after the decimal point, %f style.
inline std::string format_fixed(double v, int digits) {
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", digits, v);
  return b;
}

}  // namespace glint
