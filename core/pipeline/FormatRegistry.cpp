#include "pipeline/FormatRegistry.h"

#include <algorithm>
#include <cctype>

namespace harley::pipeline {

std::string lowerCaseName(std::string name) {
  std::transform(name.begin(), name.end(), name.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  return name;
}

bool endsInExtension(const std::string& lowerPath, const std::string& extension) {
  if (extension.empty()) return false;
  const bool needsAName = extension.front() == '.';
  if (needsAName && lowerPath.size() <= extension.size()) return false;
  return lowerPath.ends_with(lowerCaseName(extension));
}

}  // namespace harley::pipeline
