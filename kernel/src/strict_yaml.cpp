// Strict YAML loading (see strict_yaml.hpp for the rules and why).
#include "strict_yaml.hpp"

#include <fmt/format.h>
#include <sys/stat.h>
#include <yaml-cpp/eventhandler.h>

#include <fstream>
#include <sstream>
#include <unordered_map>
#include <vector>

#include "runsafe/error.hpp"
#include "runsafe/text.hpp"

namespace runsafe::detail {

namespace {

std::size_t line_of(const YAML::Mark& m) { return m.line >= 0 ? static_cast<std::size_t>(m.line) + 1 : 0; }

// Checks the event stream; throws InputError on the first violation.
class StrictChecker : public YAML::EventHandler {
 public:
  explicit StrictChecker(const std::string& name) : name_(name) {}

  void OnDocumentStart(const YAML::Mark& mark) override {
    if (++documents_ > 1) fail(mark, "only one YAML document per file is allowed (found a second '---')");
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t anchor) override { node(mark, anchor, nullptr); }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override {
    fail(mark, "aliases (*name) are not allowed in runsafe data files; write the value out");
  }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                const std::string& value) override {
    node(mark, anchor, &value);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                       YAML::EmitterStyle::value) override {
    open(mark, anchor, false);
  }
  void OnSequenceEnd() override { close(); }
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                  YAML::EmitterStyle::value) override {
    open(mark, anchor, true);
  }
  void OnMapEnd() override { close(); }
  void OnAnchor(const YAML::Mark& mark, const std::string& anchor_name) override {
    fail(mark, fmt::format("anchors (&{}) are not allowed in runsafe data files; write the value out",
                           printable_excerpt(anchor_name)));
  }

 private:
  struct Frame {
    bool map = false;
    bool expect_key = true;
    std::unordered_map<std::string, std::size_t> keys;  // key → line of its first occurrence
  };

  [[noreturn]] void fail(const YAML::Mark& mark, const std::string& what) const {
    throw InputError(name_, line_of(mark), what);
  }
  void count(const YAML::Mark& mark, YAML::anchor_t anchor) {
    if (anchor != YAML::NullAnchor)
      fail(mark, "anchors (&name) are not allowed in runsafe data files; write the value out");
    if (++nodes_ > kMaxYamlNodes)
      fail(mark, fmt::format("more than {} YAML nodes; the file is too large to be a data file", kMaxYamlNodes));
  }
  // A scalar or null (`value` null for a null node).
  void node(const YAML::Mark& mark, YAML::anchor_t anchor, const std::string* value) {
    count(mark, anchor);
    if (stack_.empty()) return;
    Frame& f = stack_.back();
    if (!f.map) return;
    if (!f.expect_key) {
      f.expect_key = true;
      return;
    }
    const std::string key = value ? *value : std::string("~");
    const auto [it, fresh] = f.keys.emplace(key, line_of(mark));
    if (!fresh)
      fail(mark, fmt::format("{}: duplicate key (first at line {}); each key may appear once",
                             printable_excerpt(key, 60), it->second));
    f.expect_key = false;
  }
  void open(const YAML::Mark& mark, YAML::anchor_t anchor, bool map) {
    count(mark, anchor);
    if (!stack_.empty() && stack_.back().map && stack_.back().expect_key)
      fail(mark, "complex keys (a list or map used as a key, '? ...') are not allowed; keys are plain text");
    if (stack_.size() >= kMaxYamlDepth)
      fail(mark, fmt::format("nested deeper than {} levels", kMaxYamlDepth));
    Frame f;
    f.map = map;
    stack_.push_back(std::move(f));
  }
  void close() {
    if (!stack_.empty()) stack_.pop_back();
    if (!stack_.empty() && stack_.back().map) stack_.back().expect_key = true;
  }

  const std::string& name_;
  std::vector<Frame> stack_;
  std::size_t documents_ = 0, nodes_ = 0;
};

}  // namespace

YAML::Node parse_yaml_strict(const std::string& text, const std::string& name) {
  if (text.size() > kMaxYamlBytes)
    throw InputError(name, 0, fmt::format("the file has {} bytes, more than the {} allowed for a YAML data file",
                                          text.size(), kMaxYamlBytes));
  const std::string_view body = strip_utf8_bom(text);
  require_utf8(body, name);
  try {
    {
      std::istringstream in{std::string(body)};
      YAML::Parser parser(in);
      StrictChecker checker(name);
      while (parser.HandleNextDocument(checker)) {
      }
    }
    return YAML::Load(std::string(body));
  } catch (const YAML::Exception& e) {
    throw InputError(name, line_of(e.mark), fmt::format("not valid YAML: {}", e.msg));
  }
}

YAML::Node load_yaml_strict(const std::filesystem::path& file) {
  const std::string name = file.string();
  struct stat st {};
  if (::stat(file.c_str(), &st) != 0) throw InputError(name, 0, "cannot read the file (it does not exist?)");
  if (!S_ISREG(st.st_mode)) throw InputError(name, 0, "not a regular file");
  if (static_cast<std::size_t>(st.st_size) > kMaxYamlBytes)
    throw InputError(name, 0, fmt::format("the file has {} bytes, more than the {} allowed for a YAML data file",
                                          st.st_size, kMaxYamlBytes));
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(name, 0, "cannot read the file");
  std::string text;
  text.resize(static_cast<std::size_t>(st.st_size));
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<std::size_t>(in.gcount()));
  if (in.bad()) throw InputError(name, 0, "read error");
  return parse_yaml_strict(text, name);
}

}  // namespace runsafe::detail
