#include "read_file.hpp"

#include <fcntl.h>
#include <linux/openat2.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <deque>
#include <map>
#include <mutex>
#include <string>
#include <vector>

#include "runsafe/output_file.hpp"

namespace runsafe::detail {

namespace {
struct Confined {
  std::string canonical;
  unsigned long long dev = 0, ino = 0;
  int fd = -1;  // -1 once closed to keep the count bounded
  std::shared_ptr<const RootDir> root;  // reopened beneath it (null: by canonical name)
  std::string rel;
};
struct ConfinedRegistry {
  std::mutex mutex;
  std::map<std::string, Confined> files;
  std::deque<std::string> open_order;  // keys whose descriptor is still open, oldest first
};
ConfinedRegistry& confined() {
  static ConfinedRegistry* r = new ConfinedRegistry;  // never destroyed: used until the process ends
  return *r;
}
// The identities noted are bounded too (a batch of a million rows): the oldest half is forgotten.
constexpr std::size_t kConfinedIdentitiesKept = 1u << 16;

int open_nointr(const char* name, int flags) {
  int fd = -1;
  do fd = ::open(name, flags);
  while (fd < 0 && errno == EINTR);
  return fd;
}
std::atomic<bool> beneath_disabled{false};
std::atomic<bool> proc_disabled{false};
std::mutex hook_mutex;
std::function<void()>& check_hook() {
  static auto* h = new std::function<void()>;  // never destroyed: tests set it from any thread
  return *h;
}
bool same_file(int fd, const Confined& c, struct stat& st) {
  return ::fstat(fd, &st) == 0 && S_ISREG(st.st_mode) && static_cast<unsigned long long>(st.st_dev) == c.dev &&
         static_cast<unsigned long long>(st.st_ino) == c.ino;
}
}  // namespace

RootDir::~RootDir() {
  if (fd >= 0) ::close(fd);
}

std::shared_ptr<const RootDir> open_root(const std::filesystem::path& dir) {
  auto r = std::make_shared<RootDir>();
  r->fd = open_nointr(dir.empty() ? "." : dir.c_str(), O_PATH | O_DIRECTORY | O_CLOEXEC);
  if (r->fd < 0) return nullptr;
  r->real = proc_fd_path(r->fd);
  if (r->real.empty()) {  // no /proc: the directory's canonical name now (the fd still bounds the open)
    std::error_code ec;
    r->real = std::filesystem::weakly_canonical(std::filesystem::absolute(dir), ec).string();
    if (ec) return nullptr;
  }
  return r;
}

int open_beneath(const RootDir& root, const std::filesystem::path& rel, int flags, bool& unsupported) {
  unsupported = false;
  if (beneath_disabled) {
    unsupported = true;
    errno = ENOSYS;
    return -1;
  }
  // Raw syscall: glibc 2.36 (Debian 12) has no wrapper.
  open_how how{};
  how.flags = static_cast<unsigned long long>(flags);
  how.resolve = RESOLVE_BENEATH | RESOLVE_NO_MAGICLINKS;
  const char* name = rel.empty() ? "." : rel.c_str();
  long fd = -1;
  do fd = ::syscall(SYS_openat2, root.fd, name, &how, sizeof how);
  while (fd < 0 && (errno == EINTR || errno == EAGAIN));  // EAGAIN: a rename raced the lookup
  if (fd < 0 && (errno == ENOSYS || errno == EPERM)) unsupported = true;
  return static_cast<int>(fd);
}

void set_open_beneath_disabled(bool disabled) { beneath_disabled = disabled; }

void set_proc_fd_disabled(bool disabled) { proc_disabled = disabled; }

std::string proc_fd_path(int fd) {
  if (proc_disabled) return {};
  char buf[4096];
  const std::string self = "/proc/self/fd/" + std::to_string(fd);
  const ssize_t n = ::readlink(self.c_str(), buf, sizeof buf - 1);
  return n > 0 ? std::string(buf, static_cast<std::size_t>(n)) : std::string();
}

int open_beneath_walk(const RootDir& root, const std::filesystem::path& rel, int flags) {
  std::vector<std::string> parts;
  for (const auto& c : rel) {
    const std::string part = c.string();
    if (part.empty() || part == ".") continue;
    if (part == ".." || part == "/") {  // never in a canonical path beneath the root
      errno = EXDEV;
      return -1;
    }
    parts.push_back(part);
  }
  if (parts.empty()) {
    errno = EISDIR;
    return -1;
  }
  int dir = root.fd;
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    int next = -1;
    do next = ::openat(dir, parts[i].c_str(), O_PATH | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
    while (next < 0 && errno == EINTR);
    const int err = errno;
    if (dir != root.fd) ::close(dir);
    if (next < 0) {
      // A link (O_NOFOLLOW with O_DIRECTORY gives ENOTDIR) or a file where a directory was.
      errno = err == ENOTDIR || err == ELOOP ? EXDEV : err;
      return -1;
    }
    dir = next;
  }
  int fd = -1;
  do fd = ::openat(dir, parts.back().c_str(), flags | O_NOFOLLOW);
  while (fd < 0 && errno == EINTR);
  const int err = errno;
  if (dir != root.fd) ::close(dir);
  errno = err;
  return fd;
}

void set_confine_check_hook(std::function<void()> hook) {
  std::lock_guard lock(hook_mutex);
  check_hook() = std::move(hook);
}

void run_confine_check_hook() {
  std::function<void()> h;
  {
    std::lock_guard lock(hook_mutex);
    h = check_hook();
  }
  if (h) h();
}

void note_confined(const std::filesystem::path& path, const std::filesystem::path& canonical, int fd,
                   std::shared_ptr<const RootDir> root, const std::filesystem::path& rel,
                   const struct stat* known) {
  struct stat st {};
  if (known)
    st = *known;
  else if (::fstat(fd, &st) != 0) {
    ::close(fd);
    return;
  }
  auto& r = confined();
  std::lock_guard lock(r.mutex);
  const std::string key = path.string();
  if (auto it = r.files.find(key); it != r.files.end() && it->second.fd >= 0) ::close(it->second.fd);
  if (r.files.size() >= kConfinedIdentitiesKept) {
    for (auto it = r.files.begin(); it != r.files.end();) {
      if (it->second.fd >= 0) ::close(it->second.fd);
      it = r.files.erase(it);
    }
    r.open_order.clear();
  }
  r.files[key] = Confined{canonical.string(), static_cast<unsigned long long>(st.st_dev),
                          static_cast<unsigned long long>(st.st_ino), fd, std::move(root), rel.string()};
  r.open_order.push_back(key);
  while (r.open_order.size() > kConfinedDescriptorsKept) {
    const auto it = r.files.find(r.open_order.front());
    r.open_order.pop_front();
    if (it != r.files.end() && it->second.fd >= 0 && it->first != key) {
      ::close(it->second.fd);
      it->second.fd = -1;
    }
  }
}

int open_checked(const std::filesystem::path& file, ReadStatus& why) {
  struct stat st {};
  bool have_st = false;
  return open_checked(file, why, st, have_st);
}

int open_checked(const std::filesystem::path& file, ReadStatus& why, struct stat& st, bool& have_st) {
  have_st = false;
  Confined c;
  {
    auto& r = confined();
    std::lock_guard lock(r.mutex);
    const auto it = r.files.find(file.string());
    if (it == r.files.end()) {
      why = ReadStatus::open_failed;
      return open_for_reading(file);
    }
    c = it->second;
    if (c.fd >= 0) {
      // The very file checked, not its name: a duplicate of the descriptor kept (read with
      // pread, so the shared offset does not matter; no /proc needed).
      const int fd = ::fcntl(c.fd, F_DUPFD_CLOEXEC, 0);
      if (fd >= 0 && same_file(fd, c, st)) {
        have_st = true;
        return fd;
      }
      if (fd >= 0) ::close(fd);
    }
  }
  // Its descriptor was closed: opened again beneath its root's descriptor (openat2, else the
  // walk down from it: nothing outside the root can be reached, whatever was renamed since), else
  // the canonical path, not following a link put there since; it must be the same file.
  constexpr int flags = O_RDONLY | O_CLOEXEC | O_NONBLOCK | O_NOFOLLOW;
  int fd = -1;
  bool unsupported = true;
  if (c.root) fd = open_beneath(*c.root, c.rel, flags, unsupported);
  if (unsupported) fd = c.root ? open_beneath_walk(*c.root, c.rel, flags) : open_nointr(c.canonical.c_str(), flags);
  if (fd < 0) {
    why = errno == ELOOP || errno == EXDEV ? ReadStatus::changed : ReadStatus::open_failed;
    return -1;
  }
  if (!same_file(fd, c, st)) {
    ::close(fd);
    why = ReadStatus::changed;
    return -1;
  }
  have_st = true;
  return fd;
}

void populate_for_writing(void* p, std::size_t bytes) noexcept {
#ifdef MADV_POPULATE_WRITE
  static const auto page = static_cast<std::uintptr_t>(::sysconf(_SC_PAGESIZE));
  if (bytes < 4 * page) return;
  const auto lo = (reinterpret_cast<std::uintptr_t>(p) + page - 1) & ~(page - 1);
  const auto hi = (reinterpret_cast<std::uintptr_t>(p) + bytes) & ~(page - 1);
  if (hi > lo) ::madvise(reinterpret_cast<void*>(lo), hi - lo, MADV_POPULATE_WRITE);
#else
  (void)p;
  (void)bytes;
#endif
}

int open_for_reading(const std::filesystem::path& file) {
  int fd = -1;
  do fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
  while (fd < 0 && errno == EINTR);
  return fd;
}

long read_at(int fd, char* buf, std::size_t size, std::uint64_t offset) {
  ssize_t got = -1;
  do got = ::pread(fd, buf, size, static_cast<off_t>(offset));
  while (got < 0 && errno == EINTR);
  return static_cast<long>(got);
}

void close_fd(int fd) { ::close(fd); }

bool note_read_descriptor(int fd) noexcept {
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) return false;
  note_input_file_id(static_cast<unsigned long long>(st.st_dev), static_cast<unsigned long long>(st.st_ino));
  return true;
}

const char* read_status_text(ReadStatus s) noexcept {
  switch (s) {
    case ReadStatus::ok: return "read";
    case ReadStatus::open_failed: return "cannot open the file";
    case ReadStatus::read_failed: return "read error";
    case ReadStatus::not_regular: return "not a regular file";
    case ReadStatus::too_large: return "the file is larger than allowed";
    case ReadStatus::changed:
      return "the file is no longer the one checked (a symbolic link or another file was put in its place)";
  }
  return "read error";
}

ReadStatus read_file(const std::filesystem::path& file, std::string& out, std::size_t max_bytes,
                     bool note_as_input) {
  out.clear();
  ReadStatus why = ReadStatus::open_failed;
  struct stat st {};
  bool have_st = false;
  const int fd = open_checked(file, why, st, have_st);
  if (fd < 0) return why;
  // A confined file's descriptor was compared by its fstat already: that one is taken.
  if ((!have_st && ::fstat(fd, &st) != 0) || st.st_size < 0) {
    close_fd(fd);
    return ReadStatus::read_failed;
  }
  // Checked on the descriptor, not the name the caller checked before (issue 23, N18).
  if (!S_ISREG(st.st_mode) || static_cast<std::uintmax_t>(st.st_size) > max_bytes) {
    close_fd(fd);
    return S_ISREG(st.st_mode) ? ReadStatus::too_large : ReadStatus::not_regular;
  }
  // Every file the kernel reads is an input of the run: no output may replace it (issue 23).
  if (note_as_input)
    note_input_file_id(static_cast<unsigned long long>(st.st_dev), static_cast<unsigned long long>(st.st_ino));
  out.reserve(static_cast<std::size_t>(st.st_size));
  populate_for_writing(out.data(), out.capacity());  // a motion file's 72 kB: fresh pages at first
  out.resize(static_cast<std::size_t>(st.st_size));
  std::size_t have = 0;
  while (have < out.size()) {
    const long got = read_at(fd, out.data() + have, out.size() - have, have);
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
