// Test support, loaded with LD_PRELOAD into the pedroute CLI: a full disk under one directory. Every
// write to a file below $PEDROUTE_TEST_FULL_DIR fails with ENOSPC once $PEDROUTE_TEST_FULL_AFTER
// bytes (default 0) have been written there, as on a file system that runs out of space. Covers the
// calls our writers reach: write/writev/pwrite (iostreams, SQLite) and fwrite (libpng via cairo).
#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include <dlfcn.h>
#include <sys/uio.h>
#include <unistd.h>

namespace {

long long budget_left = -1;  // bytes still allowed below the directory; set on first use

bool below_full_dir(int fd) {
  const char* dir = std::getenv("PEDROUTE_TEST_FULL_DIR");
  if (dir == nullptr || *dir == '\0') return false;
  char link[64], target[PATH_MAX];
  std::snprintf(link, sizeof link, "/proc/self/fd/%d", fd);
  const ssize_t n = ::readlink(link, target, sizeof target - 1);
  if (n <= 0) return false;
  target[n] = '\0';
  return std::strncmp(target, dir, std::strlen(dir)) == 0;
}

// True if `bytes` more may be written to fd; false (errno = ENOSPC) if the disk is "full".
bool may_write(int fd, size_t bytes) {
  if (!below_full_dir(fd)) return true;
  if (budget_left < 0) {
    const char* after = std::getenv("PEDROUTE_TEST_FULL_AFTER");
    budget_left = after != nullptr ? std::atoll(after) : 0;
  }
  if (static_cast<long long>(bytes) <= budget_left) {
    budget_left -= static_cast<long long>(bytes);
    return true;
  }
  budget_left = 0;
  errno = ENOSPC;
  return false;
}

template <class Fn>
Fn next(const char* name) {
  return reinterpret_cast<Fn>(dlsym(RTLD_NEXT, name));
}

}  // namespace

extern "C" {

ssize_t write(int fd, const void* buf, size_t count) {
  static auto real = next<ssize_t (*)(int, const void*, size_t)>("write");
  if (!may_write(fd, count)) return -1;
  return real(fd, buf, count);
}

ssize_t writev(int fd, const struct iovec* iov, int iovcnt) {
  static auto real = next<ssize_t (*)(int, const struct iovec*, int)>("writev");
  size_t total = 0;
  for (int k = 0; k < iovcnt; ++k) total += iov[k].iov_len;
  if (!may_write(fd, total)) return -1;
  return real(fd, iov, iovcnt);
}

ssize_t pwrite(int fd, const void* buf, size_t count, off_t offset) {
  static auto real = next<ssize_t (*)(int, const void*, size_t, off_t)>("pwrite");
  if (!may_write(fd, count)) return -1;
  return real(fd, buf, count, offset);
}

ssize_t pwrite64(int fd, const void* buf, size_t count, off_t offset) {
  static auto real = next<ssize_t (*)(int, const void*, size_t, off_t)>("pwrite64");
  if (!may_write(fd, count)) return -1;
  return real(fd, buf, count, offset);
}

size_t fwrite(const void* ptr, size_t size, size_t n, FILE* stream) {
  static auto real = next<size_t (*)(const void*, size_t, size_t, FILE*)>("fwrite");
  if (size > 0 && n > 0 && !may_write(fileno(stream), size * n)) return 0;
  return real(ptr, size, n, stream);
}

}  // extern "C"
