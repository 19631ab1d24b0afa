// Confined data paths and regular-file checks (see confine.hpp).
#include "runsafe/confine.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>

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
// The roots resolved while a ConfineRootsOnce lives on this thread (absolute root → its
// canonical path, empty when it could not be resolved).
thread_local std::vector<std::pair<fs::path, fs::path>>* root_memo = nullptr;

fs::path canonical_root(const fs::path& r) {
  const fs::path a = fs::absolute(r);
  if (root_memo)
    for (const auto& [k, v] : *root_memo)
      if (k == a) return v;
  std::error_code ec;
  fs::path c = fs::weakly_canonical(a, ec);
  if (ec) c.clear();
  if (root_memo) root_memo->emplace_back(a, c);
  return c;
}
}  // namespace

ConfineRootsOnce::ConfineRootsOnce() : outer_(root_memo) {
  if (!outer_) root_memo = &own_;
}
ConfineRootsOnce::~ConfineRootsOnce() {
  if (root_memo == &own_) root_memo = outer_;
}

fs::path resolve_confined(const fs::path& base_dir, const std::string& written, bool allow_outside,
                          const std::vector<fs::path>& roots) {
  const std::string shown = utf8_or_escaped(written);
  if (written.empty()) throw Error("empty file name");
  const fs::path rel(written);
  const fs::path base = base_dir.empty() ? fs::path(".") : base_dir;
  const fs::path full = rel.is_absolute() ? rel : base / rel;
  // Each path is resolved once per call (each component a readlink(2)): the file's canonical
  // path serves the containment check and the open below, the roots' serve both checks.
  std::error_code ec;
  fs::path cf;
  std::vector<fs::path> canonical_roots;  // empty entry: the root could not be resolved
  if (!allow_outside) {
    if (rel.is_absolute())
      throw Error(fmt::format("'{}': an absolute path is not allowed here; give a path relative to '{}'",
                              shown, utf8_or_escaped(base.string())));
    cf = fs::weakly_canonical(fs::absolute(full), ec);
    bool inside = false;
    std::string where;
    for (const fs::path& root : roots.empty() ? std::vector<fs::path>{base} : roots) {
      const fs::path r = root.empty() ? fs::path(".") : root;
      where += fmt::format("{}'{}'", where.empty() ? "" : " or ", utf8_or_escaped(r.string()));
      fs::path cr = canonical_root(r);
      if (!ec && !cr.empty() && is_within(cf, cr)) inside = true;
      canonical_roots.push_back(std::move(cr));
    }
    if (!inside) {
      if (roots.empty())
        throw Error(fmt::format("'{}' leaves the directory {} (through '..' or a symbolic link); "
                                "data files may only name files below their own directory",
                                shown, where));
      throw Error(fmt::format("'{}' leaves {} (through '..' or a symbolic link); only files below "
                              "{} may be named here",
                              shown, where, roots.size() == 1 ? "that directory" : "these directories"));
    }
  }
  struct stat st {};
  if (::stat(full.c_str(), &st) != 0) throw MissingFileError(fmt::format("'{}': no such file", shown));
  if (!S_ISREG(st.st_mode))  // before any open: opening a device may act on it
    throw Error(fmt::format("'{}' is not a regular file (a directory, device or FIFO)", shown));
  // Opened once, here, and checked on the descriptor (issue 23): the canonical path without
  // following a link put there since the check above, a regular file, inside the confinement by
  // the descriptor's own path; the reads that follow use this descriptor (read_file.hpp).
  // Inside the confinement cf is that path already (resolved without error, or the check above
  // refused the file); the descriptor's own path is checked below either way.
  std::error_code cec;
  const fs::path canonical = allow_outside ? fs::weakly_canonical(fs::absolute(full), cec) : cf;
  if (cec) throw Error(fmt::format("'{}' cannot be resolved: {}", shown, cec.message()));
  int fd = -1;
  do fd = ::open(canonical.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK | O_NOFOLLOW);
  while (fd < 0 && errno == EINTR);
  if (fd < 0)
    throw Error(errno == ELOOP ? fmt::format("'{}' changed while it was checked (a symbolic link was put in its place)", shown)
                               : fmt::format("'{}' cannot be opened", shown));
  struct stat fst {};
  if (::fstat(fd, &fst) != 0 || !S_ISREG(fst.st_mode)) {
    ::close(fd);
    throw Error(fmt::format("'{}' is not a regular file (a directory, device or FIFO)", shown));
  }
  if (!allow_outside) {
    char buf[4096];
    const std::string self = "/proc/self/fd/" + std::to_string(fd);
    const ssize_t n = ::readlink(self.c_str(), buf, sizeof buf - 1);
    if (n > 0) {  // no /proc: the check by name above stands
      const fs::path opened(std::string(buf, static_cast<std::size_t>(n)));
      bool inside = false;
      for (const fs::path& cr : canonical_roots)
        if (!cr.empty() && is_within(opened, cr)) inside = true;
      if (!inside) {
        ::close(fd);
        throw Error(fmt::format("'{}' leaves its directory (the file opened lies elsewhere: a symbolic link "
                                "was put in the path while it was checked)",
                                shown));
      }
    }
  }
  detail::note_confined(full, canonical, fd);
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
