#pragma once
// For targets whose parser reads a path: the input is written to a per-process temporary file
// (with the extension the parser dispatches on) and its path returned.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>

namespace glint::fuzz {

inline std::string dir() {
  static const std::string d = [] {
    auto p = std::filesystem::temp_directory_path() / ("glint_fuzz_" + std::to_string(::getpid()));
    std::filesystem::create_directories(p);
    return p.string();
  }();
  return d;
}

inline std::string write_input(const std::uint8_t* data, std::size_t size, const std::string& name) {
  const std::string path = dir() + "/" + name;
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) std::abort();
  if (size) std::fwrite(data, 1, size, f);
  std::fclose(f);
  return path;
}

}  // namespace glint::fuzz
