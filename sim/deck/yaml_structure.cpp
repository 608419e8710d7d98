#include "sim/deck/yaml_structure.h"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/mark.h>
#include <yaml-cpp/parser.h>

#include <map>
#include <set>
#include <sstream>
#include <vector>

#include "sim/core/error.h"

namespace sim::deck {
namespace {

class StructureCheck : public YAML::EventHandler {
 public:
  StructureCheck(const std::filesystem::path& file, std::string key_prefix)
      : file_(file.string()), prefix_(std::move(key_prefix)) {}

  void OnDocumentStart(const YAML::Mark& mark) override {
    if (++documents_ > 1)
      fail(mark, prefix_, "a second YAML document in one file (a deck file holds exactly one; remove the '---' or split the file)");
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t anchor) override { leaf(mark, anchor, nullptr); }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor, const std::string& value) override {
    leaf(mark, anchor, &value);
  }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    if (open_anchors_.count(anchor))
      fail(mark, path(), "an alias inside the collection it names (a node that contains itself)");
    const auto it = expanded_.find(anchor);
    add_nodes(mark, it == expanded_.end() ? 1 : it->second);
    completed(mark, nullptr);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                       YAML::EmitterStyle::value) override {
    open(mark, anchor, false);
  }
  void OnSequenceEnd() override { close(); }
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor, YAML::EmitterStyle::value) override {
    open(mark, anchor, true);
  }
  void OnMapEnd() override { close(); }

 private:
  struct Frame {
    bool is_map = false;
    YAML::Mark mark;
    YAML::anchor_t anchor = YAML::NullAnchor;
    long nodes = 1;                  // this collection's nodes so far, aliases expanded
    bool expecting_key = true;       // a mapping: the next node is a key
    std::string key;                 // a mapping: the key whose value comes now
    long count = 0;                  // a sequence: elements so far
    std::map<std::string, int> keys; // a mapping: key -> line it was first written on
  };

  void leaf(const YAML::Mark& mark, YAML::anchor_t anchor, const std::string* scalar) {
    if (anchor != YAML::NullAnchor) expanded_[anchor] = 1;
    add_nodes(mark, 1);
    completed(mark, scalar);
  }

  void open(const YAML::Mark& mark, YAML::anchor_t anchor, bool is_map) {
    add_nodes(mark, 1);
    Frame f;
    f.is_map = is_map;
    f.mark = mark;
    f.anchor = anchor;
    if (anchor != YAML::NullAnchor) open_anchors_.insert(anchor);
    stack_.push_back(std::move(f));
  }

  void close() {
    const Frame f = std::move(stack_.back());
    stack_.pop_back();
    if (f.anchor != YAML::NullAnchor) {
      open_anchors_.erase(f.anchor);
      expanded_[f.anchor] = f.nodes;
    }
    if (!stack_.empty()) stack_.back().nodes += f.nodes - 1;  // the opening node was counted already
    completed(f.mark, nullptr);
  }

  void add_nodes(const YAML::Mark& mark, long n) {
    total_ += n;
    if (!stack_.empty()) stack_.back().nodes += n;
    if (total_ > kMaxYamlNodes) {
      std::ostringstream s;
      s << "more than " << kMaxYamlNodes << " YAML nodes once aliases are expanded (the most a deck file may hold)";
      fail(mark, path(), s.str());
    }
  }

  // A node ended; in a mapping it was a key or a value.
  void completed(const YAML::Mark& mark, const std::string* scalar) {
    if (stack_.empty()) return;
    Frame& parent = stack_.back();
    if (!parent.is_map) {
      ++parent.count;
      return;
    }
    if (!parent.expecting_key) {
      parent.expecting_key = true;
      return;
    }
    parent.expecting_key = false;
    parent.key = scalar ? *scalar : std::string("?");
    if (!scalar) return;
    const auto [first, fresh] = parent.keys.emplace(*scalar, mark.line + 1);
    if (!fresh)
      fail(mark, path(),
           "duplicate key '" + *scalar + "' (first at line " + std::to_string(first->second) + ")");
  }

  // The key path of the node being read: "solver.t_end", "occupants[0].position.joints".
  std::string path() const {
    std::string out = prefix_;
    for (const Frame& f : stack_) {
      if (f.is_map && !f.expecting_key) out += (out.empty() ? "" : ".") + f.key;
      if (!f.is_map) out += "[" + std::to_string(f.count) + "]";
    }
    return out;
  }

  [[noreturn]] void fail(const YAML::Mark& mark, const std::string& key_path, const std::string& message) const {
    throw InputError({file_, mark.line + 1, mark.column + 1}, key_path, message);
  }

  std::string file_;
  std::string prefix_;
  std::vector<Frame> stack_;
  std::set<YAML::anchor_t> open_anchors_;
  std::map<YAML::anchor_t, long> expanded_;
  long total_ = 0;
  int documents_ = 0;
};

}  // namespace

void check_yaml_structure(std::string_view text, const std::filesystem::path& file, const std::string& key_prefix) {
  std::istringstream in{std::string(text)};
  YAML::Parser parser(in);
  StructureCheck check(file, key_prefix);
  while (parser.HandleNextDocument(check)) {
  }
}

}  // namespace sim::deck
