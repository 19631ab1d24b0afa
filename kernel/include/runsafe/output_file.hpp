#pragma once
/// \file output_file.hpp  The one way runsafe writes an output file (issue 10, "outputs that
/// cannot clobber"). Every output — traces, batch CSV/JSONL, reports, nomograms, spectra,
/// derived editions, generated motions — goes through OutputFile or write_output_file():
///
/// - the bytes go to a unique temporary file in the target's directory (mkstemp, named
///   `.<name>.tmp-XXXXXX`), are fsync'ed and renamed over the target only at commit(); until then
///   the target keeps its old content, and an error or exception removes the temporary file;
/// - the target must be absent or a regular, writable file: a directory, FIFO, device or symlink
///   is never replaced. With `RUNSAFE_ALLOW_SPECIAL_OUTPUT=1` in the environment a FIFO or
///   character device is written into directly (no temporary file) and a symlink is followed;
/// - an existing target's permission bits are kept (a new file gets 0666 & ~umask);
/// - an advisory lock (flock on `.<name>.lock` beside the target, removed at the end) makes a
///   second concurrent run on the same target fail at once with a clear message;
/// - an output that is the same file (st_dev/st_ino) as an input read by this process, or as
///   another output of this process, is refused (inputs are registered by the readers through
///   note_input_file()); so is a data file of a data directory the run uses (note_data_directory).
/// "-" means standard output (written directly).
#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>

namespace runsafe {

/// How an output is written.
struct OutputOptions {
  bool durable = true;  ///< fsync the file before the rename (off for many small trace files)
  bool track = true;    ///< remember the output for the "same file as another output" check
};

/// Remembers that this process read `file` (its st_dev/st_ino), so that no output replaces it.
/// Missing files are ignored. Thread-safe.
void note_input_file(const std::filesystem::path& file) noexcept;

/// The same by identity: the st_dev/st_ino of a file this process read, taken with fstat on the
/// descriptor it was read through (so a file renamed or replaced after the read is still the one
/// protected). The kernel's one file reader (every data file, edition, defaults, ground class,
/// design motion, record, motion set, plugin module, title block) calls it. Thread-safe.
void note_input_file_id(unsigned long long device, unsigned long long inode) noexcept;

/// Remembers that this process takes data files named `*<extension>` from directory `dir`
/// (`below`: also from its subdirectories), `what` naming the kind ("editions"): no output of
/// this run may be such a file there, existing or new. The catalogs read their files lazily, so a
/// file of the folder this run has not read (another edition, another ground class) would
/// otherwise be replaced by a trace and break every later run (issue 23, N4). Missing
/// directories are ignored. Thread-safe. Returns whether `dir` is a directory (its one `stat`,
/// so a caller that must check that need not `stat` it again).
bool note_data_directory(const std::filesystem::path& dir, const char* what, const char* extension,
                         bool below) noexcept;

/// Forgets every noted input and output (tests; a long-lived embedding between jobs).
void clear_noted_files() noexcept;

/// An output being written. Not copyable; the destructor discards an uncommitted file.
class OutputFile {
 public:
  /// Checks the target, takes the lock and creates the temporary file. Throws Error
  /// ("cannot write 'X': <why>") when any of the rules above is broken.
  explicit OutputFile(std::filesystem::path target, OutputOptions options = {});
  ~OutputFile();
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  /// Appends bytes (buffered). Throws Error on a write error.
  void write(std::string_view bytes);
  /// Flushes, fsyncs, re-checks that the target is not an input, keeps its mode and renames the
  /// temporary file over it. Throws Error (and removes the temporary file) on failure.
  void commit();
  /// Removes the temporary file and releases the lock (also done by the destructor).
  void discard() noexcept;
  /// The target as given.
  const std::filesystem::path& target() const noexcept { return target_; }

 private:
  void flush_buffer();
  void write_now(std::string_view bytes);
  std::filesystem::path target_, resolved_, temp_, lock_;
  OutputOptions options_;
  int fd_ = -1, lock_fd_ = -1;
  bool direct_ = false, stdout_ = false, done_ = false;
  int slot_temp_ = -1, slot_lock_ = -1;
  std::string buffer_;
  unsigned long long written_ = 0;  // bytes written to fd_ (where the next write starts)
};

/// Writes `text` to `target` through an OutputFile ("-" = standard output).
void write_output_file(const std::filesystem::path& target, std::string_view text, OutputOptions options = {});

}  // namespace runsafe
