#include "ssr/planning/builtin_policies.hpp"

namespace ssr::planning {

std::vector<PolicyInfo> builtin_policies() {
  std::vector<PolicyInfo> out;
  return out;
}

}  // namespace ssr::planning
