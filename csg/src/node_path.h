#pragma once
// How evaluation names a child in node paths (private to csg).

#include <cstddef>
#include <string>

#include "coons/csg/node.h"

namespace coons::csg::detail {

/// The label of child `index` in an error's node path: "[2] cube".
inline std::string ChildLabel(std::size_t index, const Node& child) {
  return "[" + std::to_string(index) + "] " + child.Name();
}

}  // namespace coons::csg::detail
