// Inside a ConfineRootsOnce (one ground class's load) resolve_confined resolves the directory of
// the files it checks once, not once per file (issue 24, the cold check's system calls). A
// directory swapped for a link after that first resolution must still not let a file outside be
// opened, and a file that is itself a link is still judged by its target.
#include <catch2/catch.hpp>
#include <filesystem>
#include <string>

#include "../../kernel/src/read_file.hpp"
#include "../report_fixture.hpp"
#include "runsafe/confine.hpp"
#include "runsafe/error.hpp"

namespace fs = std::filesystem;
using runsafe::detail::ReadStatus;

namespace {
struct MemoTree {
  fs::path dir = runsafe::test::temp_dir("confine-memo");
  fs::path root = dir / "root", outside = dir / "outside";
  MemoTree() {
    fs::create_directories(root / "sub");
    fs::create_directories(outside);
    runsafe::test::write_file(root / "sub" / "a.txt", "inside a");
    runsafe::test::write_file(root / "sub" / "b.txt", "inside b");
    runsafe::test::write_file(outside / "b.txt", "SECRET");
  }
  ~MemoTree() {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
};
// openat2 beneath the root, or the fallback walking down from it without following links.
struct BeneathMode {
  explicit BeneathMode(bool fallback) { runsafe::detail::set_open_beneath_disabled(fallback); }
  ~BeneathMode() { runsafe::detail::set_open_beneath_disabled(false); }
};
std::string read(const fs::path& p) {
  std::string out;
  REQUIRE(runsafe::detail::read_file(p, out) == ReadStatus::ok);
  return out;
}
}  // namespace

TEST_CASE("confine memo: a directory swapped for a link out after the first file of one load is refused") {
  for (const bool fallback : {false, true}) {
    for (const bool relative_link : {false, true}) {
      INFO((fallback ? "fallback walk" : "openat2") << (relative_link ? ", relative link" : ", absolute link"));
      const MemoTree t;
      const BeneathMode mode(fallback);
      const runsafe::ConfineRootsOnce once;
      CHECK(read(runsafe::resolve_confined(t.root, "sub/a.txt")) == "inside a");  // sub/ resolved here
      fs::rename(t.root / "sub", t.root / "sub-old");
      if (relative_link)
        fs::create_directory_symlink("../outside", t.root / "sub");
      else
        fs::create_directory_symlink(t.outside, t.root / "sub");
      CHECK_THROWS_WITH(runsafe::resolve_confined(t.root, "sub/b.txt"), Catch::Contains("changed while it was checked"));
    }
  }
}

TEST_CASE("confine memo: without the memo the same swap is refused by the check, as before") {
  const MemoTree t;
  CHECK(read(runsafe::resolve_confined(t.root, "sub/a.txt")) == "inside a");
  fs::rename(t.root / "sub", t.root / "sub-old");
  fs::create_directory_symlink(t.outside, t.root / "sub");
  CHECK_THROWS_WITH(runsafe::resolve_confined(t.root, "sub/b.txt"), Catch::Contains("leaves the directory"));
}

TEST_CASE("confine memo: inside one load, a file that is a link is still judged by where it leads") {
  const MemoTree t;
  const runsafe::ConfineRootsOnce once;
  CHECK(read(runsafe::resolve_confined(t.root, "sub/a.txt")) == "inside a");
  fs::create_symlink(t.outside / "b.txt", t.root / "sub" / "out.txt");
  CHECK_THROWS_WITH(runsafe::resolve_confined(t.root, "sub/out.txt"), Catch::Contains("leaves the directory"));
  fs::create_symlink("b.txt", t.root / "sub" / "in.txt");  // a link that stays inside still works
  CHECK(read(runsafe::resolve_confined(t.root, "sub/in.txt")) == "inside b");
  // Names through '..' and missing files: the same answers as without the memo.
  CHECK(read(runsafe::resolve_confined(t.root, "sub/../sub/b.txt")) == "inside b");
  CHECK_THROWS_WITH(runsafe::resolve_confined(t.root, "sub/../../outside/b.txt"), Catch::Contains("leaves the directory"));
  CHECK_THROWS_AS(runsafe::resolve_confined(t.root, "sub/none.txt"), runsafe::MissingFileError);
  CHECK_THROWS_WITH(runsafe::resolve_confined(t.root, "sub/../../outside/none.txt"), Catch::Contains("leaves the directory"));
}
