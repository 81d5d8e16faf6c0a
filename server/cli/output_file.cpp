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
#include "dynamics/util/temp_files.hpp"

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
    throw InputError(ErrorCode::io_error, flag, "cannot create a file in '" + printable(dir.string()) + "': " + std::strerror(errno));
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
    throw ComputeError(ErrorCode::io_error, "cannot move the output into place at '" + printable(path) + "': " + ec.message());
  }
}

void check_output_path(const std::string& path, const std::string& flag) {
  const fs::path p(path);
  const fs::path dir = p.has_parent_path() ? p.parent_path() : fs::path(".");
  std::error_code ec;
  if (path.empty()) throw InputError(ErrorCode::io_error, flag, "expected a file name, found an empty string");
  if (fs::is_directory(p, ec)) throw InputError(ErrorCode::io_error, flag, "'" + printable(path) + "' is a folder; expected a file name");
  if (!fs::is_directory(dir, ec))
    throw InputError(ErrorCode::io_error, flag, "the folder '" + printable(dir.string()) + "' of '" + printable(path) + "' does not exist");
  if (::access(dir.c_str(), W_OK) != 0)
    throw InputError(ErrorCode::io_error, flag, "the folder '" + printable(dir.string()) + "' is not writable");
}

std::vector<std::string> write_images_via_temp(const std::string& path, const std::string& flag,
                                               const std::function<std::vector<std::string>(const std::string&)>& write) {
  check_output_path(path, flag);
  const fs::path p(path);
  const fs::path dir = p.has_parent_path() ? p.parent_path() : fs::path(".");
  const std::string ext = p.extension().string();
  std::string tmpl = (dir / ("." + p.stem().string() + ".tmp-XXXXXX" + ext)).string();
  std::vector<char> buf(tmpl.begin(), tmpl.end());
  buf.push_back('\0');
  const int fd = ::mkstemps(buf.data(), static_cast<int>(ext.size()));
  if (fd < 0) throw InputError(ErrorCode::io_error, flag, "cannot create a file in '" + printable(dir.string()) + "': " + std::strerror(errno));
  const mode_t mask = ::umask(0);
  ::umask(mask);
  (void)::fchmod(fd, 0666 & ~mask);
  ::close(fd);
  const std::string temp(buf.data());
  register_temp_file(temp);
  const std::string temp_stem = temp.substr(0, temp.size() - ext.size());
  const std::string real_stem = path.substr(0, path.size() - ext.size());
  std::vector<std::string> written;
  try {
    written = write(temp);
  } catch (...) {
    std::error_code ec;
    fs::remove(temp, ec);
    unregister_temp_file(temp);
    throw;
  }
  std::vector<std::string> final_names;
  bool temp_used = false;
  for (const std::string& f : written) {
    temp_used |= f == temp;
    const std::string target = f.rfind(temp_stem, 0) == 0 ? real_stem + f.substr(temp_stem.size()) : f;
    if (f != target) commit_temp(f, target);
    final_names.push_back(target);
  }
  if (!temp_used) {
    std::error_code ec;
    fs::remove(temp, ec);
    unregister_temp_file(temp);
  }
  return final_names;
}

void check_stream(std::ostream& os, const std::string& what) {
  os.flush();
  if (!os) throw ComputeError(ErrorCode::io_error, "writing " + what + " failed (disk full or the output closed?)");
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
    throw InputError(ErrorCode::io_error, flag_, "'" + printable(path_) + "' is a folder; expected a file name");
  if (fs::exists(st) && !fs::is_regular_file(st)) {
    // A device or pipe: write straight to it (renaming over /dev/... would replace the device).
    file_.open(path_, std::ios::binary | std::ios::out);
  } else {
    temp_ = make_temp_beside(path_, flag_);
    file_.open(temp_, std::ios::binary | std::ios::trunc);
  }
  if (!file_) throw InputError(ErrorCode::io_error, flag_, "cannot write '" + printable(path_) + "'");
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
  if (file_.fail()) throw ComputeError(ErrorCode::io_error, "closing '" + printable(path_) + "' failed (disk full?)");
  if (!temp_.empty()) commit_temp(temp_, path_);
  committed_ = true;
}

}  // namespace glint::cli
