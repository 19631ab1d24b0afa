// Reading a whole file with POSIX calls (open, fstat, read): the bytes are copied once, into the
// string returned, and no iostream is involved. A cold process pays about 0.45 ms of page
// faults for its first std::ifstream on this project's 2-core KVM machine, a tenth of what a
// cold `check` adds to `--version` (issue 13); the kernel's data files are read here instead.
#pragma once
#include <sys/stat.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>

namespace runsafe::detail {

enum class ReadStatus {
  ok,
  open_failed,  ///< the file could not be opened (errno says why)
  read_failed,  ///< open, but fstat or read failed
  not_regular,  ///< the descriptor is not a regular file (a FIFO, device or directory swapped in)
  too_large,    ///< the descriptor's file is larger than the caller's cap
  changed,      ///< a confined file is no longer the one checked (a link or another file put in its place)
};

/// Reads `file` whole into `out` (replaced); on failure `out` is left empty. The file is opened
/// once (non-blocking, so a FIFO swapped in after the caller's checks cannot hang the read) and
/// checked on the descriptor: it must be a regular file of at most `max_bytes` (issue 23, N18).
/// A file that shrinks while read gives what it still has; one that grows gives the size
/// `fstat` saw.
/// `note_as_input` false: not noted as an input of the run (the response cache's own files, which
/// the run rewrites atomically after reading them).
ReadStatus read_file(const std::filesystem::path& file, std::string& out, std::size_t max_bytes = SIZE_MAX,
                     bool note_as_input = true);

/// Makes the whole pages inside [p, p + bytes) present and writable in one call
/// (madvise MADV_POPULATE_WRITE, Linux 5.14) instead of one page fault each when they are first
/// written: on the KVM guests measured a fault on a fresh heap page costs 7.5 us, the populate
/// 3.7 us a page (docs/performance.md, issue 24 seventh pass). Pages already present cost
/// nothing more; without the call (an older kernel) it does nothing. Blocks under 4 pages are
/// left alone (the call would cost more than it can save).
void populate_for_writing(void* p, std::size_t bytes) noexcept;

/// What a ReadStatus other than ok means, for a message ("cannot open the file", ...).
const char* read_status_text(ReadStatus s) noexcept;

/// open(2) for reading (EINTR retried, close-on-exec, non-blocking): the descriptor, or -1.
int open_for_reading(const std::filesystem::path& file);

/// A confinement root (resolve_confined), opened once per resolution before anything is checked
/// (O_PATH | O_DIRECTORY): the file is then opened beneath this descriptor, so a directory above
/// or inside the root swapped for a link pointing out cannot move the open elsewhere.
struct RootDir {
  int fd = -1;
  std::string real;  ///< the path the kernel gives the descriptor (/proc/self/fd), else its canonical path when opened
  RootDir() = default;
  RootDir(const RootDir&) = delete;
  RootDir& operator=(const RootDir&) = delete;
  ~RootDir();
};
/// Opens `dir` as a confinement root; null when it cannot be opened (a missing directory).
std::shared_ptr<const RootDir> open_root(const std::filesystem::path& dir);
/// openat2(2) with RESOLVE_BENEATH | RESOLVE_NO_MAGICLINKS from `root` (the kernel resolves `rel`
/// beneath it atomically; a component leaving it, an absolute link included, is EXDEV). -1 with
/// errno on failure; `unsupported` is set when the kernel has no openat2 (ENOSYS, Linux < 5.6) or
/// a sandbox refuses it (EPERM): the caller then falls back to opening by name.
int open_beneath(const RootDir& root, const std::filesystem::path& rel, int flags, bool& unsupported);
/// The fallback of open_beneath: `rel` (a canonical path beneath the root: no "..", no link) is
/// walked from `root`'s descriptor one component at a time, each directory opened with
/// O_NOFOLLOW from the one before and the file last with `flags` (which must hold O_NOFOLLOW), so
/// whatever is renamed meanwhile, what is opened lies beneath the root's descriptor — with no
/// need of /proc (a container or chroot may have none). -1 with errno on failure: EXDEV when a
/// directory of the path is no longer a directory (a symbolic link put in its place), ELOOP when
/// the file itself is a link.
int open_beneath_walk(const RootDir& root, const std::filesystem::path& rel, int flags);
/// Tests only: `true` makes open_beneath report `unsupported` (the fallback path).
void set_open_beneath_disabled(bool disabled);
/// Tests only: `true` makes every use of /proc/self/fd fail as it does where /proc is not mounted
/// (a container or chroot without it).
void set_proc_fd_disabled(bool disabled);
/// The path the kernel gives an open descriptor (readlink of /proc/self/fd/N); empty without /proc.
std::string proc_fd_path(int fd);
/// Tests only: `hook` runs inside resolve_confined between the check by name and the open (the
/// window a hostile data directory would use to swap a name); empty = none.
void set_confine_check_hook(std::function<void()> hook);
/// Runs the hook of set_confine_check_hook, if any.
void run_confine_check_hook();

/// Confined reads (resolve_confined, issue 23): the file a data file names is opened once, when it
/// is checked (beneath its root's descriptor with openat2, else its canonical path with
/// O_NOFOLLOW), and checked on that descriptor; the descriptor is kept here for the reads that
/// follow, so that a name swapped afterwards (a symbolic link to a file outside, another file
/// renamed over it) cannot change what is read. At most this many descriptors are kept (the
/// oldest is closed first); a read of a file whose descriptor was closed opens it again the same
/// way (beneath the root's descriptor, kept) and must find the same device + inode.
inline constexpr std::size_t kConfinedDescriptorsKept = 64;
/// Takes `fd` (open on a regular file, checked by the caller) as the confined file `path`;
/// `root` and `rel` (the path beneath it) reopen it when its descriptor has been closed (null
/// root: the canonical path with O_NOFOLLOW). `known`: the caller's fstat of `fd`, if it has one
/// (else it is taken here).
void note_confined(const std::filesystem::path& path, const std::filesystem::path& canonical, int fd,
                   std::shared_ptr<const RootDir> root = nullptr, const std::filesystem::path& rel = {},
                   const struct stat* known = nullptr);
/// A new descriptor for reading `file`: the confined file checked under that name when there is
/// one (ReadStatus::changed in `why` when it is no longer there), else open_for_reading(file).
int open_checked(const std::filesystem::path& file, ReadStatus& why);
/// The same; when it took the new descriptor's fstat (to compare a confined file with the one
/// checked) it leaves it in `st` and sets `have_st`, so the caller need not take it again.
int open_checked(const std::filesystem::path& file, ReadStatus& why, struct stat& st, bool& have_st);
/// pread(2) at `offset` with EINTR retried: bytes read, 0 at end of file, -1 on error. The
/// descriptors of open_checked may share one open file description (a dup of the one kept), so
/// reads never use its offset.
long read_at(int fd, char* buf, std::size_t size, std::uint64_t offset);
void close_fd(int fd);
/// Notes the file open on `fd` as an input of this run (note_input_file_id: no output may
/// replace it); false when fstat fails or it is not a regular file.
bool note_read_descriptor(int fd) noexcept;

/// Calls `sink(data, size)` for successive blocks of `file`, at most 16 KiB each, from one heap
/// buffer: plugin modules are hashed this way.
template <class Sink>
ReadStatus read_file_blocks(const std::filesystem::path& file, Sink&& sink) {
  ReadStatus why = ReadStatus::open_failed;
  const int fd = open_checked(file, why);
  if (fd < 0) return why;
  if (!note_read_descriptor(fd)) {  // no output of this run may replace it; a regular file only
    close_fd(fd);
    return ReadStatus::not_regular;
  }
  // On the heap, not the stack: a cold `check` hashes its plugin module here, and 16 kB of stack
  // below what the process has touched are four fresh pages (~9 us each on the machines measured,
  // docs/performance.md), where the heap has pages the freed option tree left.
  constexpr std::size_t kBlock = 16384;
  const std::unique_ptr<char[]> buf(new char[kBlock]);
  ReadStatus status = ReadStatus::ok;
  for (std::uint64_t at = 0;;) {
    const long got = read_at(fd, buf.get(), kBlock, at);
    if (got < 0) {
      status = ReadStatus::read_failed;
      break;
    }
    if (got == 0) break;
    at += static_cast<std::uint64_t>(got);
    sink(static_cast<const char*>(buf.get()), static_cast<std::size_t>(got));
  }
  close_fd(fd);
  return status;
}

}  // namespace runsafe::detail
