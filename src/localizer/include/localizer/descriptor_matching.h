#ifndef LOCALIZER_DESCRIPTOR_MATCHING_H
#define LOCALIZER_DESCRIPTOR_MATCHING_H

#include <vector>

#include <opencv2/core.hpp>

#include "localizer/feature_map.h"

namespace localizer
{
// One match of eq. 11: query row (frame feature) -> train row (map feature) and their distance
// (L2 of eq. 12, or Hamming bits).
struct DescriptorMatch
{
  int query = 0;
  int train = 0;
  float distance = 0.0F;
};

struct MatchingParams
{
  // 0 = none (the paper: every frame feature takes its nearest map feature); otherwise keep a
  // match only when best < ratio * second best (Lowe's ratio test).
  double ratio = 0.0;
  // Keep a match only when the frame feature is also the map feature's nearest (mutual best).
  bool cross_check = false;
};

// Brute-force matching (eq. 11): every query row against every train row, L2 for kFloat32
// (eq. 12), Hamming for kBinary. Query and train must have the same type and width (the caller
// checks). Many queries may pick the same train row (the paper's warning); nothing here stops it.
std::vector<DescriptorMatch> bruteForceMatch(const cv::Mat& query, const cv::Mat& train, DescriptorFormat format,
                                             const MatchingParams& params);

}  // namespace localizer

#endif  // LOCALIZER_DESCRIPTOR_MATCHING_H
