#pragma once
// Robot name lists as ROS parameters give them as text: "robot_0, robot_1" or "robot_0 robot_1".
// C++17, standard library only (shared by the explore and sim nodes).

#include <string>
#include <vector>

namespace dcros {

/// The names in `list`, split at commas and spaces, empty items dropped, in order.
inline std::vector<std::string> splitNameList(const std::string& list) {
  std::vector<std::string> out;
  std::string cur;
  for (const char ch : list + ",") {
    if (ch == ',' || ch == ' ') {
      if (!cur.empty()) out.push_back(cur);
      cur.clear();
    } else {
      cur += ch;
    }
  }
  return out;
}

}  // namespace dcros
