// Confined data paths and regular-file checks (see confine.hpp).
#include "runsafe/confine.hpp"

#include <fmt/format.h>
#include <sys/stat.h>

#include "runsafe/error.hpp"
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

fs::path resolve_confined(const fs::path& base_dir, const std::string& written, bool allow_outside,
                          const std::vector<fs::path>& roots) {
  const std::string shown = utf8_or_escaped(written);
  if (written.empty()) throw Error("empty file name");
  const fs::path rel(written);
  const fs::path base = base_dir.empty() ? fs::path(".") : base_dir;
  const fs::path full = rel.is_absolute() ? rel : base / rel;
  if (!allow_outside) {
    if (rel.is_absolute())
      throw Error(fmt::format("'{}': an absolute path is not allowed here; give a path relative to '{}'",
                              shown, utf8_or_escaped(base.string())));
    std::error_code ec;
    const fs::path cf = fs::weakly_canonical(fs::absolute(full), ec);
    bool inside = false;
    std::string where;
    for (const fs::path& root : roots.empty() ? std::vector<fs::path>{base} : roots) {
      const fs::path r = root.empty() ? fs::path(".") : root;
      where += fmt::format("{}'{}'", where.empty() ? "" : " or ", utf8_or_escaped(r.string()));
      std::error_code rec;
      const fs::path cr = fs::weakly_canonical(fs::absolute(r), rec);
      if (!ec && !rec && is_within(cf, cr)) inside = true;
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
  if (!S_ISREG(st.st_mode))
    throw Error(fmt::format("'{}' is not a regular file (a directory, device or FIFO)", shown));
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
