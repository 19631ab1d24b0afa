// Reading a whole file with POSIX calls (open, fstat, read): the bytes are copied once, into the
// string returned, and no iostream is involved. A cold process pays about 0.45 ms of page
// faults for its first std::ifstream on this project's 2-core KVM machine, a tenth of what a
// cold `check` adds to `--version` (issue 13); the kernel's data files are read here instead.
#pragma once
#include <cstddef>
#include <filesystem>
#include <string>

namespace runsafe::detail {

enum class ReadStatus {
  ok,
  open_failed,  ///< the file could not be opened (errno says why)
  read_failed,  ///< open, but fstat or read failed
};

/// Reads `file` whole into `out` (replaced); on failure `out` is left empty. A file that shrinks
/// while read gives what it still has; one that grows gives the size `fstat` saw.
ReadStatus read_file(const std::filesystem::path& file, std::string& out);

/// open(2) for reading (EINTR retried, close-on-exec): the descriptor, or -1.
int open_for_reading(const std::filesystem::path& file);
/// read(2) with EINTR retried: bytes read, 0 at end of file, -1 on error.
long read_some(int fd, char* buf, std::size_t size);
void close_fd(int fd);

/// Calls `sink(data, size)` for successive blocks of `file`, at most 16 KiB each, from a buffer
/// on the stack (no allocation, and few fresh stack pages): plugin modules are hashed this way.
template <class Sink>
ReadStatus read_file_blocks(const std::filesystem::path& file, Sink&& sink) {
  const int fd = open_for_reading(file);
  if (fd < 0) return ReadStatus::open_failed;
  char buf[16384];
  ReadStatus status = ReadStatus::ok;
  for (;;) {
    const long got = read_some(fd, buf, sizeof buf);
    if (got < 0) {
      status = ReadStatus::read_failed;
      break;
    }
    if (got == 0) break;
    sink(static_cast<const char*>(buf), static_cast<std::size_t>(got));
  }
  close_fd(fd);
  return status;
}

}  // namespace runsafe::detail
