#pragma once
// What the rasterizer's registries share (shadow filters, AO and reflection
// techniques: each a table of types made once, in registration order).
#include <string_view>
#include <vector>

namespace duo::raster {

// The entry of `table` whose `name` is `name`, or nullptr.
template <class Type>
const Type* find_named(const std::vector<Type>& table, std::string_view name) {
  for (const Type& t : table)
    if (t.name == name) return &t;
  return nullptr;
}

}  // namespace duo::raster
