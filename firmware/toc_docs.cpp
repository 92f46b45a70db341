#include "firmware/toc_docs.h"

#include <string>
#include <unordered_map>

namespace crazysim::fw {

namespace {

// clang-format off
const TocDoc kDocs[] = {
#include "firmware/toc_docs.inc"
};
// clang-format on

}  // namespace

const TocDoc* find_toc_doc(const std::string& full_name) {
  static const std::unordered_map<std::string, const TocDoc*> index = [] {
    std::unordered_map<std::string, const TocDoc*> m;
    for (const TocDoc& d : kDocs) m.emplace(d.name, &d);
    return m;
  }();
  auto it = index.find(full_name);
  return it == index.end() ? nullptr : it->second;
}

}  // namespace crazysim::fw
