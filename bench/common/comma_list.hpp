// bench/common/comma_list.hpp — "a,b,,c" → {"a", "b", "c"}: the benches' list options
// (--planners, --problems).
#pragma once

#include <sstream>
#include <string>
#include <vector>

namespace ece::bench {

inline std::vector<std::string> commaList(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  for (std::string item; std::getline(in, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}

}  // namespace ece::bench
