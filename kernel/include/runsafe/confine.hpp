#pragma once
/// \file confine.hpp  Data paths written inside data files (a batch row's `motion`, a ground
/// class's `file:`) are resolved against the directory of the file that names them and may not
/// leave it: no absolute path, no `..` out of it, no symbolic link pointing outside, and only a
/// regular file (not a directory, device or FIFO). Otherwise a CSV or YAML file could make
/// runsafe read, hash or quote any file of the machine (`../../etc/passwd`, `/dev/zero`).
/// Callers that must reach outside (the user asked explicitly) pass `allow_outside`.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "runsafe/error.hpp"

namespace runsafe {

/// Thrown by resolve_confined when the path stays inside but names no file (a caller may treat
/// a missing optional file differently from a refused one).
class MissingFileError : public Error {
 public:
  using Error::Error;
};

/// Resolves `written` (as written in the data file) against `base_dir`. Throws Error with a
/// message that says why it was refused; never reads the file. Returns base_dir / written.
/// The file is opened here, once (its canonical path, O_NOFOLLOW), and checked on the descriptor:
/// a regular file whose opened path lies inside the confinement. The descriptor is kept for the
/// reads of the returned path that follow (every kernel reader), so that a name swapped after
/// the check (a symbolic link to a file outside) is not what is read (issue 23).
/// `roots`: the directories the file may lie below (empty: `base_dir` only), e.g. a motion set's
/// data root when `base_dir` is the set's own folder. The containment check comes first, so a
/// missing file outside is refused as outside; a missing file inside throws MissingFileError.
std::filesystem::path resolve_confined(const std::filesystem::path& base_dir, const std::string& written,
                                       bool allow_outside = false,
                                       const std::vector<std::filesystem::path>& roots = {});

/// While one lives on the calling thread, resolve_confined opens and resolves each root
/// directory once, not once per file: the loader of one data file (a ground class naming six
/// motion files in its own directory) holds one for the time it reads that file. Every file is
/// still opened beneath the root's descriptor kept from that first open. The canonical path of
/// each directory holding the files checked is resolved once too (a file that is itself a link,
/// or missing, is resolved whole, as without it); a directory swapped for a link after that is
/// still refused by the open beneath the root ("changed while it was checked"). Thread-local,
/// for the lifetime of the object only: nothing is remembered across loads or requests. Nests
/// (the outermost one counts).
class ConfineRootsOnce {
 public:
  ConfineRootsOnce();
  ~ConfineRootsOnce();
  ConfineRootsOnce(const ConfineRootsOnce&) = delete;
  ConfineRootsOnce& operator=(const ConfineRootsOnce&) = delete;

  struct Memo;  ///< the roots opened while this one lives (defined in confine.cpp)

 private:
  Memo* outer_;
  std::unique_ptr<Memo> own_;
};

/// Throws InputError(file, 0, …) unless `file` is a regular file of at most `max_bytes`;
/// `what` names the kind of file ("record", "batch file").
void require_regular_file(const std::filesystem::path& file, std::uintmax_t max_bytes, const std::string& what);

/// Largest record file read [bytes] (512 MiB: about 25 million samples as text).
inline constexpr std::uintmax_t kMaxRecordBytes = 512ull << 20;
/// Largest batch CSV file read [bytes] (1 GiB; rows are streamed).
inline constexpr std::uintmax_t kMaxBatchBytes = 1ull << 30;
/// Largest trace JSON or design-motion CSV read [bytes].
inline constexpr std::uintmax_t kMaxTraceBytes = 64ull << 20;

}  // namespace runsafe
