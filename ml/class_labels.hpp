#pragma once
// Mapping between arbitrary integer class labels and 0..K-1 indices (sorted labels).
#include <algorithm>
#include <set>
#include <vector>

#include "ml/error.hpp"

namespace sievelab::ml {
struct ClassLabels {
  std::vector<int> labels;  // sorted

  static ClassLabels from(const std::vector<int>& y) {
    std::set<int> s(y.begin(), y.end());
    if (s.size() < 2) throw MlError("classification needs at least two classes in the training data");
    return {std::vector<int>(s.begin(), s.end())};
  }
  int count() const { return static_cast<int>(labels.size()); }
  int index(int label) const {
    return static_cast<int>(std::lower_bound(labels.begin(), labels.end(), label) - labels.begin());
  }
  std::vector<int> indices(const std::vector<int>& y) const {
    std::vector<int> out;
    for (int v : y) out.push_back(index(v));
    return out;
  }
};
}  // namespace sievelab::ml
