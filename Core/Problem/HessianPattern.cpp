#include "Core/Problem/HessianPattern.h"

#include <algorithm>

namespace spacetime {

HessianPattern::HessianPattern(const TranscriptionPoints& points, bool freeFinalTime, int finalTimeIndex) {
  for (const EvaluationPoint& p : points.all) {
    const int nc = static_cast<int>(p.cols.size());
    std::vector<int> index(nc * nc, -1);
    for (int a = 0; a < nc; ++a)
      for (int b = 0; b < nc; ++b) index[a * nc + b] = entry(p.cols[a], p.cols[b]);
    ofPoint_.push_back(std::move(index));
  }
  for (const AdjacentPair& pair : points.pairs) {
    const int nu = static_cast<int>(pair.cols.size());
    std::vector<int> index(nu * nu, -1);
    for (int i = 0; i < nu; ++i)
      for (int j = 0; j <= i; ++j) index[i * nu + j] = entry(pair.cols[i], pair.cols[j]);
    ofPair_.push_back(std::move(index));
  }
  if (freeFinalTime)
    for (int j = 0; j <= finalTimeIndex; ++j) ofFinalTime_.push_back(entry(finalTimeIndex, j));
}

int HessianPattern::entry(int a, int b) {
  const auto key = std::make_pair(std::max(a, b), std::min(a, b));
  auto it = entries_.find(key);
  if (it == entries_.end()) {
    it = entries_.emplace(key, static_cast<int>(rows_.size())).first;
    rows_.push_back(key.first);
    cols_.push_back(key.second);
  }
  return it->second;
}

}  // namespace spacetime
