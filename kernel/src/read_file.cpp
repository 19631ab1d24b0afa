#include "read_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>

namespace runsafe::detail {

int open_for_reading(const std::filesystem::path& file) {
  int fd = -1;
  do fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
  while (fd < 0 && errno == EINTR);
  return fd;
}

long read_some(int fd, char* buf, std::size_t size) {
  ssize_t got = -1;
  do got = ::read(fd, buf, size);
  while (got < 0 && errno == EINTR);
  return static_cast<long>(got);
}

void close_fd(int fd) { ::close(fd); }

ReadStatus read_file(const std::filesystem::path& file, std::string& out) {
  out.clear();
  const int fd = open_for_reading(file);
  if (fd < 0) return ReadStatus::open_failed;
  struct stat st {};
  if (::fstat(fd, &st) != 0 || st.st_size < 0) {
    close_fd(fd);
    return ReadStatus::read_failed;
  }
  out.resize(static_cast<std::size_t>(st.st_size));
  std::size_t have = 0;
  while (have < out.size()) {
    const long got = read_some(fd, out.data() + have, out.size() - have);
    if (got < 0) {
      close_fd(fd);
      out.clear();
      return ReadStatus::read_failed;
    }
    if (got == 0) break;  // the file shrank
    have += static_cast<std::size_t>(got);
  }
  close_fd(fd);
  out.resize(have);
  return ReadStatus::ok;
}

}  // namespace runsafe::detail
