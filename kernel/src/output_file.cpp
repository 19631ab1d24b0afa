// Output files that cannot clobber (see output_file.hpp for the rules and why).
#include "runsafe/output_file.hpp"

#include "plugin_guard_detail.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "runsafe/error.hpp"

namespace runsafe {
namespace fs = std::filesystem;

namespace {

using FileId = std::pair<dev_t, ino_t>;

struct DataDir {
  FileId id;
  std::string shown, what, extension;
  bool below = false;
};
struct Noted {
  std::mutex mutex;
  std::set<FileId> inputs, outputs;
  std::set<std::string> output_paths;
  std::vector<DataDir> data_dirs;
};

Noted& noted() {
  static Noted n;
  return n;
}

// Temporary and lock files to remove when SIGINT/SIGTERM/SIGHUP ends the process. Fixed slots, so
// the handler only reads plain memory and calls unlink() (async-signal-safe).
struct CleanupSlot {
  std::atomic<bool> used{false};
  char path[4096] = {};
};
CleanupSlot g_slots[64];

extern "C" void remove_temporaries(int) {
  for (auto& s : g_slots)
    if (s.used.load()) ::unlink(s.path);
}

extern "C" void remove_temporaries_and_reraise(int sig) {
  remove_temporaries(sig);
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

void install_cleanup_handlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    // The CLI's plugin guards own these signals: they run this cleanup first (plugin_guard.cpp).
    if (detail::chain_interrupt_cleanup(&remove_temporaries)) return;
    for (int sig : {SIGINT, SIGTERM, SIGHUP}) {
      struct sigaction old {};
      if (sigaction(sig, nullptr, &old) != 0) continue;
      if (old.sa_handler != SIG_DFL) continue;  // an embedder's handler stays in charge
      struct sigaction sa {};
      sa.sa_handler = remove_temporaries_and_reraise;
      sigemptyset(&sa.sa_mask);
      sigaction(sig, &sa, nullptr);
    }
  });
}

int take_slot(const fs::path& p) {
  const std::string s = p.string();
  if (s.size() >= sizeof(CleanupSlot::path)) return -1;
  for (int i = 0; i < static_cast<int>(std::size(g_slots)); ++i) {
    bool expected = false;
    if (g_slots[i].used.load() || !g_slots[i].used.compare_exchange_strong(expected, true)) continue;
    // Mark unused while the path is copied, so the handler never reads a half-written one.
    g_slots[i].used.store(false);
    std::memcpy(g_slots[i].path, s.c_str(), s.size() + 1);
    g_slots[i].used.store(true);
    return i;
  }
  return -1;  // more than 64 outputs open at once: no signal cleanup for this one
}

void release_slot(int& i) {
  if (i >= 0) g_slots[i].used.store(false);
  i = -1;
}

[[noreturn]] void fail(const fs::path& target, const std::string& why) {
  throw Error("cannot write '" + target.string() + "': " + why);
}

std::string sys_error() { return std::strerror(errno); }

bool allow_special() {
  const char* v = std::getenv("RUNSAFE_ALLOW_SPECIAL_OUTPUT");
  return v != nullptr && std::string_view(v) == "1";
}

mode_t current_umask() {
  static const mode_t m = [] {
    const mode_t u = ::umask(022);
    ::umask(u);
    return u;
  }();
  return m;
}

std::string path_key(const fs::path& p) {
  std::error_code ec;
  fs::path a = fs::weakly_canonical(fs::absolute(p, ec), ec);
  return (ec ? p : a).string();
}

void write_all(int fd, const char* data, std::size_t n, const fs::path& target) {
  while (n > 0) {
    const ssize_t w = ::write(fd, data, n);
    if (w < 0) {
      if (errno == EINTR) continue;
      fail(target, sys_error());
    }
    data += w;
    n -= static_cast<std::size_t>(w);
  }
}

}  // namespace

void note_input_file(const fs::path& file) noexcept {
  struct stat st {};
  if (::stat(file.c_str(), &st) != 0) return;
  Noted& n = noted();
  std::lock_guard<std::mutex> lock(n.mutex);
  try {
    n.inputs.insert({st.st_dev, st.st_ino});
  } catch (...) {  // out of memory: the check is lost for this file, nothing else
  }
}

void note_input_file_id(unsigned long long device, unsigned long long inode) noexcept {
  Noted& n = noted();
  std::lock_guard<std::mutex> lock(n.mutex);
  try {
    n.inputs.insert({static_cast<dev_t>(device), static_cast<ino_t>(inode)});
  } catch (...) {  // out of memory: the check is lost for this file, nothing else
  }
}

bool note_data_directory(const fs::path& dir, const char* what, const char* extension, bool below) noexcept {
  struct stat st {};
  if (::stat(dir.empty() ? "." : dir.c_str(), &st) != 0 || !S_ISDIR(st.st_mode)) return false;
  Noted& n = noted();
  std::lock_guard<std::mutex> lock(n.mutex);
  try {
    for (const auto& d : n.data_dirs)
      if (d.id == FileId{st.st_dev, st.st_ino} && d.extension == extension && d.below == below) return true;
    n.data_dirs.push_back({{st.st_dev, st.st_ino}, dir.string(), what, extension, below});
  } catch (...) {  // out of memory: the check is lost for this directory, nothing else
  }
  return true;
}

namespace {
// The data directory `target` (its parent `dir`) would be a data file of, if any: the
// directory itself, or (for the kinds read from subdirectories too) one above it, compared by
// identity on the canonical path's ancestors.
const DataDir* data_dir_of(Noted& n, const fs::path& dir, const fs::path& target) {
  if (n.data_dirs.empty()) return nullptr;
  const std::string ext = target.extension().string();
  std::error_code ec;
  fs::path p = fs::weakly_canonical(fs::absolute(dir, ec), ec);
  if (ec) return nullptr;
  for (bool first = true;; first = false) {
    struct stat st {};
    if (::stat(p.c_str(), &st) == 0)
      for (const auto& d : n.data_dirs)
        if (d.extension == ext && (first || d.below) && d.id == FileId{st.st_dev, st.st_ino}) return &d;
    if (p == p.root_path() || p.parent_path() == p) return nullptr;
    p = p.parent_path();
  }
}
}  // namespace

void clear_noted_files() noexcept {
  Noted& n = noted();
  std::lock_guard<std::mutex> lock(n.mutex);
  n.data_dirs.clear();
  n.inputs.clear();
  n.outputs.clear();
  n.output_paths.clear();
}

OutputFile::OutputFile(fs::path target, OutputOptions options) : target_(std::move(target)), options_(options) {
  if (target_ == "-") {
    stdout_ = true;
    return;
  }
  if (target_.empty()) fail(target_, "empty file name");
  fs::path effective = target_;
  const bool special_ok = allow_special();
  struct stat st {};
  bool exists = ::lstat(effective.c_str(), &st) == 0;
  if (!exists && errno != ENOENT) fail(target_, sys_error());
  if (exists && S_ISLNK(st.st_mode)) {
    if (!special_ok)
      fail(target_, "it is a symbolic link; refusing to replace it (write to the file it points to, or set "
                    "RUNSAFE_ALLOW_SPECIAL_OUTPUT=1 to follow it)");
    std::error_code ec;
    effective = fs::weakly_canonical(effective, ec);
    if (ec) fail(target_, "cannot resolve the symbolic link: " + ec.message());
    exists = ::lstat(effective.c_str(), &st) == 0;
  }
  Noted& n = noted();
  if (exists) {
    if (S_ISDIR(st.st_mode)) fail(target_, "it is a directory");
    if (S_ISFIFO(st.st_mode) || S_ISCHR(st.st_mode)) {
      if (!special_ok)
        fail(target_, std::string("it is a ") + (S_ISFIFO(st.st_mode) ? "FIFO" : "device") +
                          "; refusing to replace it (use '-' for standard output, or set "
                          "RUNSAFE_ALLOW_SPECIAL_OUTPUT=1 to write into it)");
      fd_ = ::open(effective.c_str(), O_WRONLY | O_NOCTTY | O_CLOEXEC);
      if (fd_ < 0) fail(target_, sys_error());
      direct_ = true;
      return;
    }
    if (!S_ISREG(st.st_mode)) fail(target_, "it is not a regular file");
    if (::access(effective.c_str(), W_OK) != 0 || (st.st_mode & 0222) == 0)
      fail(target_, "the file is read-only; refusing to replace it");
    std::lock_guard<std::mutex> lock(n.mutex);
    if (n.inputs.count({st.st_dev, st.st_ino}))
      fail(target_, "it is also an input of this run; refusing to overwrite an input");
    if (n.outputs.count({st.st_dev, st.st_ino}))
      fail(target_, "it is already another output of this run");
  }
  {
    std::lock_guard<std::mutex> lock(n.mutex);
    const std::string key = path_key(effective);
    if (n.output_paths.count(key)) fail(target_, "it is already another output of this run");
  }

  fs::path dir = effective.parent_path();
  if (dir.empty()) dir = ".";
  {
    std::lock_guard<std::mutex> lock(n.mutex);
    if (const DataDir* d = data_dir_of(n, dir, effective))
      fail(target_, "it would be a data file of the directory of " + d->what + " this run reads ('" + d->shown +
                        "'): later runs would read the output as data; refusing to write it there");
  }
  const std::string name = effective.filename().string();
  install_cleanup_handlers();

  // Advisory lock beside the target. After flock succeeds, the path must still name the locked
  // inode (a previous holder may have unlinked it in between); otherwise try again.
  lock_ = dir / ("." + name + ".lock");
  for (int attempt = 0;; ++attempt) {
    lock_fd_ = ::open(lock_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW, 0600);
    if (lock_fd_ < 0) fail(target_, "cannot create its lock file '" + lock_.string() + "': " + sys_error());
    if (::flock(lock_fd_, LOCK_EX | LOCK_NB) != 0) {
      const int e = errno;
      ::close(lock_fd_);
      lock_fd_ = -1;
      if (e == EWOULDBLOCK)
        fail(target_, "another runsafe process is writing it now (lock '" + lock_.string() +
                          "'); run one at a time or choose another output");
      errno = e;
      fail(target_, "cannot lock '" + lock_.string() + "': " + sys_error());
    }
    struct stat held {}, now {};
    if (::fstat(lock_fd_, &held) == 0 && ::lstat(lock_.c_str(), &now) == 0 && held.st_dev == now.st_dev &&
        held.st_ino == now.st_ino)
      break;
    ::close(lock_fd_);
    lock_fd_ = -1;
    if (attempt >= 20) fail(target_, "its lock file keeps changing; another process is writing it");
  }
  slot_lock_ = take_slot(lock_);

  std::string tmpl = (dir / ("." + name + ".tmp-XXXXXX")).string();
  fd_ = ::mkostemp(tmpl.data(), O_CLOEXEC);
  if (fd_ < 0) {
    const std::string why = sys_error();
    discard();
    fail(target_, "cannot create a temporary file in '" + dir.string() + "': " + why);
  }
  temp_ = tmpl;
  slot_temp_ = take_slot(temp_);
  // Keep the target's permission bits; a new file gets what open(..., 0666) would give.
  const mode_t mode = exists ? (st.st_mode & 07777) : (0666 & ~current_umask());
  if (::fchmod(fd_, mode) != 0) {
    const std::string why = sys_error();
    discard();
    fail(target_, why);
  }
  resolved_ = effective;  // messages keep the name as given; the rename goes to the resolved path
  if (options_.track) {
    std::lock_guard<std::mutex> lock(n.mutex);
    try {
      n.output_paths.insert(path_key(effective));
    } catch (...) {
    }
  }
}

OutputFile::~OutputFile() {
  if (!done_) discard();
}

void OutputFile::write(std::string_view bytes) {
  if (done_) fail(target_, "already committed");
  if (buffer_.empty() && bytes.size() >= (1u << 20)) {
    write_now(bytes);  // a caller's large block goes out as it is (no copy into the buffer)
    return;
  }
  buffer_.append(bytes);
  if (buffer_.size() >= (1u << 20)) flush_buffer();
}

void OutputFile::write_now(std::string_view bytes) {
  if (stdout_) {
    if (std::fwrite(bytes.data(), 1, bytes.size(), stdout) != bytes.size())
      throw Error("cannot write to standard output");
    return;
  }
  write_all(fd_, bytes.data(), bytes.size(), target_);
  if (options_.durable && !direct_) {
    // Start writing these bytes to the disk now (asynchronously), so that commit()'s fsync
    // waits only for the last ones rather than for the whole file (a 50 MB batch CSV: ~50 ms).
    // Only a hint: an error here is found again by the fsync.
    (void)::sync_file_range(fd_, static_cast<off_t>(written_), static_cast<off_t>(bytes.size()),
                            SYNC_FILE_RANGE_WRITE);
  }
  written_ += bytes.size();
}

void OutputFile::flush_buffer() {
  if (buffer_.empty()) return;
  write_now(buffer_);
  buffer_.clear();
}

void OutputFile::commit() {
  if (done_) return;
  try {
    flush_buffer();
  } catch (...) {
    discard();
    throw;
  }
  if (stdout_) {
    done_ = true;
    if (std::fflush(stdout) != 0) throw Error("cannot write to standard output");
    return;
  }
  if (direct_) {
    done_ = true;
    const int rc = ::close(fd_);
    fd_ = -1;
    if (rc != 0) fail(target_, sys_error());
    return;
  }
  if (options_.durable && ::fsync(fd_) != 0) {
    const std::string why = sys_error();
    discard();
    fail(target_, why);
  }
  const int rc = ::close(fd_);
  fd_ = -1;
  if (rc != 0) {
    const std::string why = sys_error();
    discard();
    fail(target_, why);
  }
  // An input read after this output was opened (batch motion files) must not be replaced either.
  struct stat st {};
  if (::lstat(resolved_.c_str(), &st) == 0) {
    bool is_input = false;
    {
      Noted& n = noted();
      std::lock_guard<std::mutex> lock(n.mutex);
      is_input = n.inputs.count({st.st_dev, st.st_ino}) > 0;
    }
    if (is_input) {
      discard();
      fail(target_, "it is also an input of this run; refusing to overwrite an input");
    }
    if (!S_ISREG(st.st_mode)) {
      discard();
      fail(target_, "it is no longer a regular file; refusing to replace it");
    }
  }
  if (::rename(temp_.c_str(), resolved_.c_str()) != 0) {
    const std::string why = sys_error();
    discard();
    fail(target_, why);
  }
  release_slot(slot_temp_);
  temp_.clear();
  if (options_.track && ::stat(resolved_.c_str(), &st) == 0) {
    Noted& n = noted();
    std::lock_guard<std::mutex> lock(n.mutex);
    try {
      n.outputs.insert({st.st_dev, st.st_ino});
    } catch (...) {
    }
  }
  discard();  // releases the lock (the temporary file is gone)
  done_ = true;
}

void OutputFile::discard() noexcept {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  if (!temp_.empty()) ::unlink(temp_.c_str());
  temp_.clear();
  release_slot(slot_temp_);
  if (lock_fd_ >= 0) {
    ::unlink(lock_.c_str());  // while still holding it: see the re-check in the constructor
    ::close(lock_fd_);
    lock_fd_ = -1;
  }
  release_slot(slot_lock_);
  buffer_.clear();
  done_ = true;
}

void write_output_file(const fs::path& target, std::string_view text, OutputOptions options) {
  OutputFile out(target, options);
  out.write(text);
  out.commit();
}

}  // namespace runsafe
