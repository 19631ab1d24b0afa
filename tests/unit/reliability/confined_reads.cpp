// Issue 23 item 7: a confined read (a batch row's motion, a ground class's design motion, a motion
// set's record) is opened once, when it is checked, and read from that descriptor: a symbolic
// link or another file put in its place after the check is not what is read.
#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <functional>
#include <string>

#include "../../kernel/src/read_file.hpp"
#include "../report_fixture.hpp"
#include "runsafe/confine.hpp"
#include "runsafe/error.hpp"
#include "runsafe/records.hpp"
#include "runsafe/units.hpp"

namespace fs = std::filesystem;
using runsafe::detail::ReadStatus;

namespace {
struct Tree {
  fs::path dir = runsafe::test::temp_dir("confined");
  fs::path root = dir / "root", secret = dir / "outside" / "secret.txt";
  Tree() {
    fs::create_directories(root);
    fs::create_directories(secret.parent_path());
    runsafe::test::write_file(secret, "SECRET");
  }
  ~Tree() {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
  // The name now points outside: the swap a hostile data directory would make after the check.
  void swap_in_link(const fs::path& p) const {
    fs::remove(p);
    fs::create_symlink(secret, p);
  }
};
}  // namespace

TEST_CASE("confined reads: a symbolic link swapped in after the check is not followed") {
  const Tree t;
  runsafe::test::write_file(t.root / "a.txt", "checked");
  // The check refuses the link itself, as before.
  fs::create_symlink(t.secret, t.root / "link.txt");
  CHECK_THROWS_WITH(runsafe::resolve_confined(t.root, "link.txt"), Catch::Contains("leaves the directory"));

  const fs::path p = runsafe::resolve_confined(t.root, "a.txt");
  t.swap_in_link(p);
  std::string out;
  REQUIRE(runsafe::detail::read_file(p, out) == ReadStatus::ok);
  CHECK(out == "checked");  // the file checked, from its descriptor (the name now reads "SECRET")
  std::string blocks;
  CHECK(runsafe::detail::read_file_blocks(p, [&](const char* d, std::size_t n) { blocks.append(d, n); }) ==
        ReadStatus::ok);
  CHECK(blocks == "checked");
  // Checked again, the name is refused.
  CHECK_THROWS_WITH(runsafe::resolve_confined(t.root, "a.txt"), Catch::Contains("leaves the directory"));
}

TEST_CASE("confined reads: past the descriptors kept, a swap is refused by device and inode") {
  const Tree t;
  const std::size_t n = runsafe::detail::kConfinedDescriptorsKept + 2;
  std::vector<fs::path> paths;
  for (std::size_t i = 0; i < n; ++i) {
    runsafe::test::write_file(t.root / ("r" + std::to_string(i)), "checked");
    paths.push_back(runsafe::resolve_confined(t.root, "r" + std::to_string(i)));
  }
  // The first two have had their descriptors closed: the canonical path is opened again,
  // without following a link, and must be the file checked.
  t.swap_in_link(paths[0]);
  std::string out;
  CHECK(runsafe::detail::read_file(paths[0], out) == ReadStatus::changed);
  CHECK(out.empty());
  // Another regular file renamed over it (written while the checked one still exists: a file
  // deleted first may give its inode number to the next one, which device + inode cannot tell).
  runsafe::test::write_file(t.root / "other", "OTHER");
  fs::rename(t.root / "other", paths[1]);
  CHECK(runsafe::detail::read_file(paths[1], out) == ReadStatus::changed);
  CHECK_THAT(runsafe::detail::read_status_text(ReadStatus::changed), Catch::Contains("no longer the one checked"));
  // The newest still have theirs.
  t.swap_in_link(paths[n - 1]);
  REQUIRE(runsafe::detail::read_file(paths[n - 1], out) == ReadStatus::ok);
  CHECK(out == "checked");
}

TEST_CASE("confined reads: a batch row's record swapped for a link after the check reads the checked file") {
  // Through a public reader: read_record of the resolved path reads the descriptor, not the name.
  const Tree t;
  std::string rec;
  for (int i = 0; i < 400; ++i) rec += std::to_string(0.01 * i) + " " + std::to_string(100.0 * ((i % 7) - 3)) + "\n";
  runsafe::test::write_file(t.root / "m.txt", rec);
  const fs::path p = runsafe::resolve_confined(t.root, "m.txt");
  t.swap_in_link(p);  // "SECRET" is not a record: reading it would be an error naming its text
  runsafe::RecordOptions o;
  o.unit = runsafe::AccelUnit::gal;
  CHECK(runsafe::read_record(p, o).size() == 400);
}

namespace {
// How the file is opened beneath its root: openat2, or the fallback of a kernel without it
// (ENOSYS) or a sandbox refusing it (EPERM), with /proc mounted or not (a container or chroot
// without /proc: the fallback must then confine the open by other means, never pass unchecked).
enum class Mode { openat2, fallback, fallback_no_proc };
const char* mode_name(Mode m) {
  return m == Mode::openat2 ? "openat2 RESOLVE_BENEATH" : m == Mode::fallback ? "fallback (no openat2)" : "fallback, no /proc";
}
constexpr Mode kModes[] = {Mode::openat2, Mode::fallback, Mode::fallback_no_proc};
struct OpenMode {
  explicit OpenMode(Mode m) {
    runsafe::detail::set_open_beneath_disabled(m != Mode::openat2);
    runsafe::detail::set_proc_fd_disabled(m == Mode::fallback_no_proc);
  }
  ~OpenMode() {
    runsafe::detail::set_open_beneath_disabled(false);
    runsafe::detail::set_proc_fd_disabled(false);
  }
};
// Runs `swap` between resolve_confined's check by name and its open (the window a hostile data
// directory would use).
struct SwapBetweenCheckAndOpen : OpenMode {
  SwapBetweenCheckAndOpen(std::function<void()> swap, Mode m) : OpenMode(m) {
    runsafe::detail::set_confine_check_hook(std::move(swap));
  }
  ~SwapBetweenCheckAndOpen() { runsafe::detail::set_confine_check_hook({}); }
};
}  // namespace

TEST_CASE("confined reads: a directory inside the root swapped for a link out between check and open is refused") {
  for (const Mode m : kModes) {
    INFO(mode_name(m));
    const Tree t;
    fs::create_directories(t.root / "sub");
    runsafe::test::write_file(t.root / "sub" / "b.txt", "checked");
    runsafe::test::write_file(t.secret.parent_path() / "b.txt", "SECRET");
    const SwapBetweenCheckAndOpen swap(
        [&] {
          fs::rename(t.root / "sub", t.root / "sub-old");
          fs::create_directory_symlink(t.secret.parent_path(), t.root / "sub");
        },
        m);
    CHECK_THROWS_WITH(runsafe::resolve_confined(t.root, "sub/b.txt"), Catch::Contains("changed while it was checked"));
  }
}

TEST_CASE("confined reads: a directory above the root swapped for a link out between check and open") {
  // The open is beneath the root's descriptor, opened before the check (openat2, or the fallback's
  // walk down from it one component at a time, no link followed): the file checked is what is
  // read, the root having merely moved; the file outside, now at the old name, is never read.
  for (const Mode m : kModes) {
    INFO(mode_name(m));
    const Tree t;
    const fs::path top = t.dir / "top", root = top / "root", evil = t.dir / "evil";
    fs::create_directories(root);
    fs::create_directories(evil / "root");
    runsafe::test::write_file(root / "a.txt", "checked");
    runsafe::test::write_file(evil / "root" / "a.txt", "SECRET");
    const SwapBetweenCheckAndOpen swap(
        [&] {
          fs::rename(top, t.dir / "top-moved");
          fs::create_directory_symlink(evil, top);
        },
        m);
    const fs::path p = runsafe::resolve_confined(root, "a.txt");
    std::string out;
    REQUIRE(runsafe::detail::read_file(p, out) == ReadStatus::ok);
    CHECK(out == "checked");
  }
}

TEST_CASE("confined reads without openat2 or /proc: what is checked is what is read") {
  for (const Mode m : kModes) {
    INFO(mode_name(m));
    const OpenMode mode(m);
    const Tree t;
    fs::create_directories(t.root / "real");
    runsafe::test::write_file(t.root / "real" / "c.txt", "inside");
    fs::create_directory_symlink("real", t.root / "rel");
    // A link inside the root still works; one leading out is refused by the check.
    const fs::path p = runsafe::resolve_confined(t.root, "rel/c.txt");
    std::string out;
    REQUIRE(runsafe::detail::read_file(p, out) == ReadStatus::ok);
    CHECK(out == "inside");
    fs::create_symlink(t.secret, t.root / "out.txt");
    CHECK_THROWS_WITH(runsafe::resolve_confined(t.root, "out.txt"), Catch::Contains("leaves the directory"));
    // The name swapped for a link after the check: the descriptor kept is read, not the name.
    runsafe::test::write_file(t.root / "d.txt", "checked");
    const fs::path q = runsafe::resolve_confined(t.root, "d.txt");
    t.swap_in_link(q);
    REQUIRE(runsafe::detail::read_file(q, out) == ReadStatus::ok);
    CHECK(out == "checked");
    std::string blocks;
    CHECK(runsafe::detail::read_file_blocks(q, [&](const char* d, std::size_t n) { blocks.append(d, n); }) ==
          ReadStatus::ok);
    CHECK(blocks == "checked");
  }
}

TEST_CASE("confined reads: links that stay inside keep working, absolute or relative") {
  const Tree t;
  fs::create_directories(t.root / "real");
  runsafe::test::write_file(t.root / "real" / "c.txt", "inside");
  fs::create_directory_symlink(t.root / "real", t.root / "abs");  // absolute target, inside
  fs::create_directory_symlink("real", t.root / "rel");
  fs::create_symlink("real/c.txt", t.root / "file-link.txt");
  for (const char* name : {"abs/c.txt", "rel/c.txt", "file-link.txt", "real/../real/c.txt"}) {
    INFO(name);
    const fs::path p = runsafe::resolve_confined(t.root, name);
    std::string out;
    REQUIRE(runsafe::detail::read_file(p, out) == ReadStatus::ok);
    CHECK(out == "inside");
  }
}

TEST_CASE("confined reads: past the descriptors kept, the reopen is beneath the root even if a directory moved") {
  for (const Mode m : kModes) {
    INFO(mode_name(m));
    const OpenMode mode(m);
    const Tree t;
    fs::create_directories(t.root / "sub");
    runsafe::test::write_file(t.root / "sub" / "first", "checked");
    const fs::path first = runsafe::resolve_confined(t.root, "sub/first");
    for (std::size_t i = 0; i < runsafe::detail::kConfinedDescriptorsKept + 1; ++i) {
      runsafe::test::write_file(t.root / ("r" + std::to_string(i)), "x");
      (void)runsafe::resolve_confined(t.root, "r" + std::to_string(i));
    }
    // `first`'s descriptor is closed: its directory is swapped for a link out; the reopen (beneath
    // the root kept with it) refuses the link, and device + inode would refuse the other file.
    fs::rename(t.root / "sub", t.root / "sub-old");
    fs::create_directory_symlink(t.secret.parent_path(), t.root / "sub");
    runsafe::test::write_file(t.secret.parent_path() / "first", "SECRET");
    std::string out;
    CHECK(runsafe::detail::read_file(first, out) == ReadStatus::changed);
    CHECK(out.empty());
  }
}
