#include "dynamics/util/input_file.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <system_error>

#include "dynamics/core/error.hpp"

namespace glint {

std::string printable(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  auto escape = [&](unsigned char c) {
    char buf[8];
    std::snprintf(buf, sizeof buf, "\\x%02X", c);
    out += buf;
  };
  const std::size_t n = text.size();
  for (std::size_t i = 0; i < n;) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (c < 0x80) {
      if (c >= 0x20 && c != 0x7f) out += static_cast<char>(c);
      else if (c == '\n' || c == '\t') out += static_cast<char>(c);
      else escape(c);
      ++i;
      continue;
    }
    // Keep well-formed UTF-8 (messages use ≥, °, ω); escape anything else byte by byte.
    std::size_t len = c >= 0xF0 && c <= 0xF4 ? 4 : c >= 0xE0 ? 3 : c >= 0xC2 && c <= 0xDF ? 2 : 0;
    if (c >= 0xF5) len = 0;
    bool ok = len > 0 && i + len <= n;
    for (std::size_t k = 1; ok && k < len; ++k) ok = (static_cast<unsigned char>(text[i + k]) & 0xC0) == 0x80;
    if (ok && len == 3) {
      const unsigned char d = static_cast<unsigned char>(text[i + 1]);
      ok = !(c == 0xE0 && d < 0xA0) && !(c == 0xED && d >= 0xA0);  // overlong, surrogates
    }
    if (ok && len == 4) {
      const unsigned char d = static_cast<unsigned char>(text[i + 1]);
      ok = !(c == 0xF0 && d < 0x90) && !(c == 0xF4 && d >= 0x90);
    }
    if (ok) {
      out.append(text, i, len);
      i += len;
    } else {
      escape(c);
      ++i;
    }
  }
  return out;
}

std::uintmax_t check_input_file(const std::string& path, const std::string& where, const std::string& what,
                                std::uintmax_t max_bytes) {
  namespace fs = std::filesystem;
  const std::string shown = printable(path);
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec || !fs::exists(st)) throw InputError(ErrorCode::file_not_found, where, "cannot open the " + what + " '" + shown + "' (no such file)");
  if (fs::is_directory(st)) throw InputError(ErrorCode::not_a_regular_file, where, "the " + what + " '" + shown + "' is a folder, not a file");
  if (!fs::is_regular_file(st))
    throw InputError(ErrorCode::not_a_regular_file, where, "the " + what + " '" + shown + "' is not a regular file (a device, pipe or socket)");
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec) throw InputError(ErrorCode::file_not_found, where, "cannot read the " + what + " '" + shown + "': " + ec.message());
  if (size > max_bytes)
    throw InputError(ErrorCode::file_too_large, where, "the " + what + " '" + shown + "' has " + std::to_string(size) +
                                                  " bytes, more than the limit of " + std::to_string(max_bytes) +
                                                  " (docs/limits.md)");
  return size;
}

std::string read_input_file(const std::string& path, const std::string& where, const std::string& what,
                            std::uintmax_t max_bytes) {
  check_input_file(path, where, what, max_bytes);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(ErrorCode::file_not_found, where, "cannot open the " + what + " '" + printable(path) + "'");
  std::string text;
  // Read at most max_bytes + 1: the file may have grown since the size check.
  char buf[1 << 16];
  while (in.read(buf, sizeof buf) || in.gcount() > 0) {
    text.append(buf, static_cast<std::size_t>(in.gcount()));
    if (text.size() > max_bytes)
      throw InputError(ErrorCode::file_too_large, where, "the " + what + " '" + printable(path) + "' is larger than the limit of " +
                                                    std::to_string(max_bytes) + " bytes (docs/limits.md)");
  }
  if (in.bad()) throw InputError(ErrorCode::file_not_found, where, "cannot read the " + what + " '" + printable(path) + "'");
  return text;
}

}  // namespace glint
