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
//
// The result is always that of bruteForceMatchOpenCv (below), bit for bit. Float descriptors whose
// values are all integers, with every row's squared norm at most 2^22 (SIFT's: OpenCV stores them
// as integers 0..255, norm about 512), take a faster path on CPUs with AVX2 and FMA: a blocked
// dot-product kernel, |q|^2 + |t|^2 - 2 q.t. On such rows every partial sum is an integer below
// 2^24, which float represents exactly, so the squared distances are the same exact integers
// whatever the order of the sums, and their square roots, the ranking (the same tie rule: the
// first row wins) and the ratio test are those of cv::BFMatcher. Anything else (fractional
// values, larger norms, binary descriptors, widths not a multiple of 8) goes to cv::BFMatcher.
std::vector<DescriptorMatch> bruteForceMatch(const cv::Mat& query, const cv::Mat& train, DescriptorFormat format,
                                             const MatchingParams& params);

// The same matching through cv::BFMatcher (knnMatch, and match() the other way for the cross-check):
// the reference bruteForceMatch is tested against.
std::vector<DescriptorMatch> bruteForceMatchOpenCv(const cv::Mat& query, const cv::Mat& train, DescriptorFormat format,
                                                   const MatchingParams& params);

// Whether bruteForceMatch takes its exact fast path for these descriptors on this CPU.
bool bruteForceMatchIsFast(const cv::Mat& query, const cv::Mat& train, DescriptorFormat format);

}  // namespace localizer

#endif  // LOCALIZER_DESCRIPTOR_MATCHING_H
