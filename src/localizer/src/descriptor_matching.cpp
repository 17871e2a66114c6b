#include "localizer/descriptor_matching.h"

#include <opencv2/features2d.hpp>

namespace localizer
{
std::vector<DescriptorMatch> bruteForceMatch(const cv::Mat& query, const cv::Mat& train, DescriptorFormat format,
                                             const MatchingParams& params)
{
  std::vector<DescriptorMatch> out;
  if (query.empty() || train.empty())
  {
    return out;
  }
  const int norm = format == DescriptorFormat::kFloat32 ? cv::NORM_L2 : cv::NORM_HAMMING;
  cv::BFMatcher matcher(norm, false);
  const bool ratio = params.ratio > 0.0 && train.rows >= 2;
  std::vector<std::vector<cv::DMatch>> knn;
  matcher.knnMatch(query, train, knn, ratio ? 2 : 1);

  std::vector<int> best_query_of_train;
  if (params.cross_check)
  {
    std::vector<cv::DMatch> back;
    matcher.match(train, query, back);
    best_query_of_train.assign(static_cast<std::size_t>(train.rows), -1);
    for (const cv::DMatch& m : back)
    {
      best_query_of_train[static_cast<std::size_t>(m.queryIdx)] = m.trainIdx;
    }
  }
  out.reserve(knn.size());
  for (const std::vector<cv::DMatch>& k : knn)
  {
    if (k.empty())
    {
      continue;
    }
    if (ratio && k.size() >= 2 && !(k[0].distance < params.ratio * k[1].distance))
    {
      continue;
    }
    if (params.cross_check && best_query_of_train[static_cast<std::size_t>(k[0].trainIdx)] != k[0].queryIdx)
    {
      continue;
    }
    out.push_back(DescriptorMatch{k[0].queryIdx, k[0].trainIdx, k[0].distance});
  }
  return out;
}

}  // namespace localizer
