#include "common/files.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <system_error>

#include <unistd.h>

namespace pedroute {
namespace fs = std::filesystem;

FileError::FileError(fs::path path, std::string reason)
    : std::runtime_error(path.string() + ": " + reason), path_(std::move(path)), reason_(std::move(reason)) {}

namespace {

// errno's text when the C library left one (a stream failure without errno says only what failed).
std::string system_reason(const std::string& what) {
  const int e = errno;
  return e != 0 ? what + ": " + std::strerror(e) : what;
}

}  // namespace

void create_output_directory(const fs::path& dir) {
  if (dir.empty()) return;
  std::error_code ec;
  if (fs::is_directory(dir, ec)) return;
  if (fs::exists(dir, ec)) throw FileError(dir, "cannot create the output directory: a file of that name exists");
  fs::create_directories(dir, ec);
  if (ec) throw FileError(dir, "cannot create the output directory: " + ec.message());
}

AtomicFile::AtomicFile(fs::path target) : target_(std::move(target)) {
  if (target_.has_parent_path()) create_output_directory(target_.parent_path());
  std::error_code ec;
  if (fs::is_directory(target_, ec)) throw FileError(target_, "cannot write the file: a directory of that name exists");
  temp_ = target_;
  temp_ += ".tmp-" + std::to_string(::getpid());
}

AtomicFile::~AtomicFile() {
  if (!committed_) {
    std::error_code ec;
    fs::remove(temp_, ec);
  }
}

void AtomicFile::commit() {
  std::error_code ec;
  fs::rename(temp_, target_, ec);
  if (ec) throw FileError(target_, "cannot move the finished file into place: " + ec.message());
  committed_ = true;
}

void write_file_atomically(const fs::path& path, std::string_view content) {
  AtomicFile file(path);
  {
    errno = 0;
    std::ofstream out(file.temp_path(), std::ios::binary);
    if (!out) throw FileError(path, system_reason("cannot create the file"));
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    // A full disk may only show when the buffer is flushed: close explicitly and check.
    out.close();
    if (!out) throw FileError(path, system_reason("cannot write the file"));
  }
  file.commit();
}

std::string read_file(const fs::path& path) {
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (!fs::exists(status)) throw FileError(path, "no such file");
  if (fs::is_directory(status)) throw FileError(path, "is a directory, not a file");
  errno = 0;
  std::ifstream in(path, std::ios::binary);
  if (!in) throw FileError(path, system_reason("cannot open the file"));
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) throw FileError(path, system_reason("cannot read the file"));
  return buffer.str();
}

}  // namespace pedroute
