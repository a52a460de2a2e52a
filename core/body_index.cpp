#include "core/body_index.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace fdem {

BodyIndex::BodyIndex(std::vector<std::int64_t> ids) : ids_(std::move(ids)) {
  std::sort(ids_.begin(), ids_.end());
  const auto dup = std::adjacent_find(ids_.begin(), ids_.end());
  if (dup != ids_.end())
    throw std::invalid_argument("BodyIndex: body id " + std::to_string(*dup) +
                                " appears more than once");
}

std::size_t BodyIndex::index_of(std::int64_t id) const {
  const auto it = std::lower_bound(ids_.begin(), ids_.end(), id);
  if (it == ids_.end() || *it != id)
    throw std::out_of_range("BodyIndex: contact refers to body id " + std::to_string(id) +
                            ", which is not in the body list");
  return static_cast<std::size_t>(it - ids_.begin());
}

}  // namespace fdem
