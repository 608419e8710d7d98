#include "sim/deck/load_test_map.h"

#include "sim/deck/readers.h"
#include "sim/deck/schema.h"
#include "sim/deck/value.h"

namespace sim {

TestMap load_test_map(const std::filesystem::path& path) {
  deck::LoadContext context;
  std::filesystem::path resolved;
  const YAML::Node root = context.load(path, {}, {path.string(), 0, 0}, "", &resolved);
  if (!root.IsMap())
    throw InputError({resolved.string(), 1, 1}, "", "expected a test mapping (channels: [{test: ..., sim: ...}]), found " +
                                                        std::string(root.IsNull() ? "an empty file" : "something else"));
  const deck::Value map = deck::Value::root(root, resolved, deck::test_map_file_schema(), UnitSystem::SI, &context);
  deck::validate(map);
  return {deck::read_test_channels(map), decimal_mark_from_name(map["decimal"].present() ? map["decimal"].choice() : "")};
}

}  // namespace sim
