// SPDX-License-Identifier: Apache-2.0
#include "ssr/mapping/key_index.hpp"

#include <algorithm>

namespace ssr::mapping {

void KeyIndex::clear() {
  keys_.clear();
  if (++stamp_ == 0) {  // wrapped: slots of long ago would read as filled
    std::fill(slots_.begin(), slots_.end(), Slot{});
    stamp_ = 1;
  }
}

void KeyIndex::grow() {
  slots_.assign(2 * slots_.size(), Slot{});
  stamp_ = 1;
  const std::size_t mask = slots_.size() - 1;
  for (std::uint32_t id = 0; id < keys_.size(); ++id) {
    std::size_t i = home(keys_[id]);
    while (slots_[i].stamp == stamp_) i = (i + 1) & mask;
    slots_[i] = {keys_[id], id, stamp_};
  }
}

}  // namespace ssr::mapping
