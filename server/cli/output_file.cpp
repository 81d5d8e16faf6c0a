#include "server/cli/output_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <system_error>
#include <vector>

#include "dynamics/core/error.hpp"
#include "dynamics/util/input_file.hpp"
#include "server/cli/output_cleanup.hpp"

namespace glint::cli {
namespace fs = std::filesystem;

std::string make_temp_beside(const std::string& path, const std::string& flag) {
  const fs::path p(path);
  const fs::path dir = p.has_parent_path() ? p.parent_path() : fs::path(".");
  std::string tmpl = (dir / ("." + p.filename().string() + ".tmp-XXXXXX")).string();
  std::vector<char> buf(tmpl.begin(), tmpl.end());
  buf.push_back('\0');
  const int fd = ::mkstemp(buf.data());
  if (fd < 0)
    throw InputError("cannot_write", flag, "cannot create a file in '" + printable(dir.string()) + "': " + std::strerror(errno));
  // mkstemp makes the file 0600; give it the permissions a plain create would (0666 & ~umask).
  const mode_t mask = ::umask(0);
  ::umask(mask);
  (void)::fchmod(fd, 0666 & ~mask);
  ::close(fd);
  std::string temp(buf.data());
  register_temp_file(temp);
  return temp;
}

void commit_temp(const std::string& temp, const std::string& path) {
  std::error_code ec;
  fs::rename(temp, path, ec);
  unregister_temp_file(temp);
  if (ec) {
    fs::remove(temp, ec);
    throw ComputeError("io_error", "cannot move the output into place at '" + printable(path) + "': " + ec.message());
  }
}

void check_stream(std::ostream& os, const std::string& what) {
  os.flush();
  if (!os) throw ComputeError("io_error", "writing " + what + " failed (disk full or the output closed?)");
}

OutputFile::OutputFile(std::string path, std::string flag) : path_(std::move(path)), flag_(std::move(flag)) {}

OutputFile::~OutputFile() {
  if (!temp_.empty() && !committed_) {
    file_.close();
    std::error_code ec;
    fs::remove(temp_, ec);
    unregister_temp_file(temp_);
  }
}

std::ostream& OutputFile::open() {
  if (path_.empty()) return std::cout;
  if (opened_) return file_;
  opened_ = true;
  std::error_code ec;
  const auto st = fs::status(path_, ec);
  if (fs::exists(st) && fs::is_directory(st))
    throw InputError("cannot_write", flag_, "'" + printable(path_) + "' is a folder; expected a file name");
  if (fs::exists(st) && !fs::is_regular_file(st)) {
    // A device or pipe: write straight to it (renaming over /dev/... would replace the device).
    file_.open(path_, std::ios::binary | std::ios::out);
  } else {
    temp_ = make_temp_beside(path_, flag_);
    file_.open(temp_, std::ios::binary | std::ios::trunc);
  }
  if (!file_) throw InputError("cannot_write", flag_, "cannot write '" + printable(path_) + "'");
  return file_;
}

void OutputFile::commit() {
  if (committed_) return;
  if (path_.empty()) {
    check_stream(std::cout, "standard output");
    committed_ = true;
    return;
  }
  open();
  check_stream(file_, "'" + printable(path_) + "'");
  file_.close();
  if (file_.fail()) throw ComputeError("io_error", "closing '" + printable(path_) + "' failed (disk full?)");
  if (!temp_.empty()) commit_temp(temp_, path_);
  committed_ = true;
}

}  // namespace glint::cli
