// Output files are never half-written: content goes to "<name>.tmp-<pid>" beside the target and is
// renamed into place only when complete (rename is atomic on POSIX within one file system). Every
// failure a user can cause — a path that is a directory, a directory that cannot be created, a full
// disk — is a FileError naming the path and the reason; the CLI reports it with exit status 2.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>

namespace pedroute {

class FileError : public std::runtime_error {
 public:
  FileError(std::filesystem::path path, std::string reason);
  const std::filesystem::path& path() const { return path_; }
  const std::string& reason() const { return reason_; }

 private:
  std::filesystem::path path_;
  std::string reason_;
};

// Creates `dir` and its parents if needed; FileError if that fails or a path component is a file.
void create_output_directory(const std::filesystem::path& dir);

void write_file_atomically(const std::filesystem::path& path, std::string_view content);

// For writers that need a real file (SQLite, cairo): write to temp_path(), then commit().
// Destroying an uncommitted AtomicFile removes the temporary file.
class AtomicFile {
 public:
  explicit AtomicFile(std::filesystem::path target);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  const std::filesystem::path& target() const { return target_; }
  const std::filesystem::path& temp_path() const { return temp_; }
  void commit();

 private:
  std::filesystem::path target_, temp_;
  bool committed_ = false;
};

// The whole content of a regular file; FileError if it is missing, a directory or unreadable.
std::string read_file(const std::filesystem::path& path);

}  // namespace pedroute
