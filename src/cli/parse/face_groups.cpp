#include "cli/parse/face_groups.h"

#include <algorithm>
#include <cctype>
#include <set>

#include "cli/parse/usage_error.h"

namespace unfurl::cli {
namespace {

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out(1);
  for (char c : s) {
    if (c == sep)
      out.emplace_back();
    else
      out.back().push_back(c);
  }
  return out;
}

}  // namespace

FaceGroups parse_face_groups(const std::string& text) {
  FaceGroups g;
  if (text == "all") {
    g.all = true;
    return g;
  }
  const std::string form = " (give all, or face numbers such as 0,1,2, groups separated by '/': 0,1/3,4)";
  std::set<int> seen;
  for (const std::string& group : split(text, '/')) {
    std::vector<int> faces;
    for (const std::string& item : split(group, ',')) {
      if (item.empty() || item.size() > 9 ||
          !std::all_of(item.begin(), item.end(), [](unsigned char c) { return std::isdigit(c) != 0; }))
        throw UsageError("--join-faces: '" + item + "' in '" + text + "' is not a face number" + form);
      const int k = std::stoi(item);
      if (!seen.insert(k).second)
        throw UsageError("--join-faces: face " + item + " is given twice in '" + text + "'" + form);
      faces.push_back(k);
    }
    if (faces.size() < 2)
      throw UsageError("--join-faces: the group '" + group + "' has one face: a join needs two or more" + form);
    g.groups.push_back(std::move(faces));
  }
  return g;
}

}  // namespace unfurl::cli
