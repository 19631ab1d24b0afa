// Confined data paths and regular-file checks (see confine.hpp).
#include "runsafe/confine.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <memory>

#include "runsafe/error.hpp"
#include "read_file.hpp"
#include "runsafe/text.hpp"

namespace runsafe {
namespace fs = std::filesystem;

namespace {
bool is_within(const fs::path& inner, const fs::path& outer) {
  auto i = inner.begin();
  for (auto o = outer.begin(); o != outer.end(); ++o, ++i) {
    if (o->empty()) continue;  // a trailing separator
    if (i == inner.end() || *i != *o) return false;
  }
  return true;
}
}  // namespace

struct ConfineRootsOnce::Memo {
  std::vector<std::pair<fs::path, std::shared_ptr<const detail::RootDir>>> roots;  // absolute path → opened
  std::vector<std::pair<fs::path, fs::path>> dirs;  // absolute directory of a file → its canonical path
};

namespace {
thread_local ConfineRootsOnce::Memo* root_memo = nullptr;

// The root opened beneath which a file is opened; once per ConfineRootsOnce (a null entry: the
// root could not be opened, remembered too).
std::shared_ptr<const detail::RootDir> opened_root(const fs::path& r) {
  if (!root_memo) return detail::open_root(r);
  const fs::path a = fs::absolute(r);
  for (const auto& [k, v] : root_memo->roots)
    if (k == a) return v;
  auto d = detail::open_root(r);
  root_memo->roots.emplace_back(a, d);
  return d;
}

// weakly_canonical(a) of an absolute path. Inside a ConfineRootsOnce the directory part is
// resolved once for all the files named in it (weakly_canonical costs a readlink per component:
// six motion files below a five-deep data directory were 36 of a cold check's system calls); a
// last component that exists and is no symbolic link then adds only itself, as weakly_canonical
// would. Anything else (a link, a missing file, ".", "..") takes the whole call. What the memo
// can get wrong is bounded by the open: a directory of the path swapped for a link after its
// first resolution is still opened beneath the root's descriptor (openat2 RESOLVE_BENEATH, or the
// walk without following links), which refuses a way out as "changed while it was checked", the
// same refusal as the same swap made between today's check and open.
// `st` and `have_st`: the lstat taken on that fast path, which is the file's stat(2) too (no link).
fs::path confined_canonical(const fs::path& a, std::error_code& ec, struct stat& st, bool& have_st) {
  const fs::path name = a.filename();
  have_st = false;
  if (root_memo && !name.empty() && name != "." && name != "..") {
    struct stat ls {};
    if (::lstat(a.c_str(), &ls) == 0 && !S_ISLNK(ls.st_mode)) {
      st = ls;
      have_st = true;
      const fs::path dir = a.parent_path();
      for (const auto& [k, v] : root_memo->dirs)
        if (k == dir) return v / name;
      std::error_code dec;
      fs::path c = fs::weakly_canonical(dir, dec);
      if (!dec) {
        root_memo->dirs.emplace_back(dir, c);
        return c / name;
      }
    }
  }
  return fs::weakly_canonical(a, ec);
}
}  // namespace

ConfineRootsOnce::ConfineRootsOnce() : outer_(root_memo) {
  if (!outer_) {
    own_ = std::make_unique<Memo>();
    root_memo = own_.get();
  }
}
ConfineRootsOnce::~ConfineRootsOnce() {
  if (own_ && root_memo == own_.get()) root_memo = outer_;
}

fs::path resolve_confined(const fs::path& base_dir, const std::string& written, bool allow_outside,
                          const std::vector<fs::path>& roots) {
  const std::string shown = utf8_or_escaped(written);
  if (written.empty()) throw Error("empty file name");
  const fs::path rel(written);
  const fs::path base = base_dir.empty() ? fs::path(".") : base_dir;
  const fs::path full = rel.is_absolute() ? rel : base / rel;
  // Each root is opened first, once: what is checked and what is opened are then both beneath
  // that very directory, whatever is renamed above or inside it meanwhile (issue 23).
  std::vector<std::shared_ptr<const detail::RootDir>> dirs;
  std::shared_ptr<const detail::RootDir> root;  // the one the file lies beneath
  std::error_code cec;
  struct stat st {};
  bool have_st = false;
  const fs::path canonical = confined_canonical(fs::absolute(full), cec, st, have_st);
  if (!allow_outside) {
    if (rel.is_absolute())
      throw Error(fmt::format("'{}': an absolute path is not allowed here; give a path relative to '{}'",
                              shown, utf8_or_escaped(base.string())));
    std::string where;
    for (const fs::path& r0 : roots.empty() ? std::vector<fs::path>{base} : roots) {
      const fs::path r = r0.empty() ? fs::path(".") : r0;
      where += fmt::format("{}'{}'", where.empty() ? "" : " or ", utf8_or_escaped(r.string()));
      dirs.push_back(opened_root(r));
    }
    for (const auto& d : dirs)
      if (d && !cec && is_within(canonical, fs::path(d->real))) {
        root = d;
        break;
      }
    if (!root) {
      if (roots.empty())
        throw Error(fmt::format("'{}' leaves the directory {} (through '..' or a symbolic link); "
                                "data files may only name files below their own directory",
                                shown, where));
      throw Error(fmt::format("'{}' leaves {} (through '..' or a symbolic link); only files below "
                              "{} may be named here",
                              shown, where, roots.size() == 1 ? "that directory" : "these directories"));
    }
  }
  if (!have_st && ::stat(full.c_str(), &st) != 0) throw MissingFileError(fmt::format("'{}': no such file", shown));
  if (!S_ISREG(st.st_mode))  // before any open: opening a device may act on it
    throw Error(fmt::format("'{}' is not a regular file (a directory, device or FIFO)", shown));
  if (cec) throw Error(fmt::format("'{}' cannot be resolved: {}", shown, cec.message()));
  detail::run_confine_check_hook();
  // Opened once, here, and checked on the descriptor (issue 23). Confined: beneath the root's
  // descriptor by openat2(RESOLVE_BENEATH), the kernel refusing any component that leads out of
  // it (a directory swapped for a link since the check, an absolute link). The path opened is the
  // canonical one, relative to the root: the links inside that the check followed are already
  // resolved, so a link that stays inside keeps working. Without openat2 (ENOSYS, or EPERM in a
  // sandbox) the same path is walked down from the root's descriptor one component at a time, no
  // link followed (open_beneath_walk): as confined, and with no need of /proc, which a container
  // or chroot may lack (an earlier fallback compared /proc/self/fd paths and, without /proc,
  // passed unchecked). Not confined (allow_outside): the canonical path with O_NOFOLLOW.
  constexpr int flags = O_RDONLY | O_CLOEXEC | O_NONBLOCK | O_NOFOLLOW;
  const fs::path beneath = root ? canonical.lexically_relative(fs::path(root->real)) : fs::path();
  int fd = -1;
  bool unsupported = true;
  if (root) fd = detail::open_beneath(*root, beneath, flags, unsupported);
  if (root && unsupported)
    fd = detail::open_beneath_walk(*root, beneath, flags);
  else if (!root)
    do fd = ::open(canonical.c_str(), flags);
    while (fd < 0 && errno == EINTR);
  if (fd < 0)
    throw Error(errno == ELOOP ? fmt::format("'{}' changed while it was checked (a symbolic link was put in its place)", shown)
                : errno == EXDEV
                    ? fmt::format("'{}' changed while it was checked (a directory of its path was replaced by a "
                                  "symbolic link leading out of its directory)",
                                  shown)
                    : fmt::format("'{}' cannot be opened", shown));
  struct stat fst {};
  if (::fstat(fd, &fst) != 0 || !S_ISREG(fst.st_mode)) {
    ::close(fd);
    throw Error(fmt::format("'{}' is not a regular file (a directory, device or FIFO)", shown));
  }
  detail::note_confined(full, canonical, fd, root, beneath, &fst);
  return full;
}

void require_regular_file(const fs::path& file, std::uintmax_t max_bytes, const std::string& what) {
  const std::string name = utf8_or_escaped(file.string());
  struct stat st {};
  if (::stat(file.c_str(), &st) != 0) throw InputError(name, 0, fmt::format("cannot open the {} file", what));
  if (!S_ISREG(st.st_mode))
    throw InputError(name, 0, fmt::format("the {} file is not a regular file (a directory, device or FIFO)", what));
  if (static_cast<std::uintmax_t>(st.st_size) > max_bytes)
    throw InputError(name, 0,
                     fmt::format("the {} file has {} bytes, more than the {} MiB allowed", what,
                                 static_cast<std::uintmax_t>(st.st_size), max_bytes >> 20));
}

}  // namespace runsafe
