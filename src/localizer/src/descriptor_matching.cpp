#include "localizer/descriptor_matching.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstring>

#include <opencv2/features2d.hpp>

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#include <immintrin.h>
#define LOCALIZER_MATCH_AVX2 1
#endif

namespace localizer
{
namespace
{
// Largest squared norm of a row for which every partial sum of |q - t|^2 or q.t stays an integer
// of at most 2^24 (exact in float): |q - t|^2 <= (|q| + |t|)^2 <= 4 x 2^22.
constexpr float kMaxExactSquaredNorm = 4194304.0F;  // 2^22

// The k nearest train rows of every query row (k = 1 or 2), as cv::batchDistance keeps them: a row
// replaces a kept one only when its distance is smaller (ties keep the earlier row), -1 = none.
struct Nearest
{
  int k = 1;
  std::vector<int> index;    // query row x k
  std::vector<float> dist;   // query row x k, L2 distance
  std::vector<int> reverse;  // per train row: its nearest query row (only with the cross-check)
  std::vector<float> reverse_dist;
};

// Inserts train row j at distance d into one query's k kept rows, the rule of cv::batchDistance
// (distances compared as the bits of positive floats).
inline void keep(int k, int j, float d, int* index, float* dist)
{
  int di;
  std::memcpy(&di, &d, sizeof(di));
  int last;
  std::memcpy(&last, &dist[k - 1], sizeof(last));
  if (!(di < last))
  {
    return;
  }
  int i = k - 2;
  for (; i >= 0; --i)
  {
    int cur;
    std::memcpy(&cur, &dist[i], sizeof(cur));
    if (!(cur > di))
    {
      break;
    }
    index[i + 1] = index[i];
    dist[i + 1] = dist[i];
  }
  index[i + 1] = j;
  dist[i + 1] = d;
}

#ifdef LOCALIZER_MATCH_AVX2
bool cpuHasAvx2Fma()
{
  static const bool has = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
  return has;
}

// Squared norm of every row; false when a value is not an integer (NaN and inf included) or a row's
// squared norm exceeds kMaxExactSquaredNorm. cols is a multiple of 8.
__attribute__((target("avx2,fma"))) bool exactSquaredNormsAvx2(const cv::Mat& m, std::vector<float>* norms)
{
  norms->resize(static_cast<std::size_t>(m.rows));
  for (int r = 0; r < m.rows; ++r)
  {
    const float* p = m.ptr<float>(r);
    __m256 acc = _mm256_setzero_ps();
    __m256 bad = _mm256_setzero_ps();
    for (int c = 0; c < m.cols; c += 8)
    {
      const __m256 v = _mm256_loadu_ps(p + c);
      // Not an integer (or NaN): floor(v) != v. inf passes here and fails the norm below.
      bad = _mm256_or_ps(bad, _mm256_cmp_ps(_mm256_floor_ps(v), v, _CMP_NEQ_UQ));
      acc = _mm256_fmadd_ps(v, v, acc);
    }
    if (_mm256_movemask_ps(bad) != 0)
    {
      return false;
    }
    // Every partial sum is an integer <= 2^24 unless the bound fails, which a sum above it shows.
    const __m128 s4 = _mm_add_ps(_mm256_castps256_ps128(acc), _mm256_extractf128_ps(acc, 1));
    const __m128 s2 = _mm_add_ps(s4, _mm_movehl_ps(s4, s4));
    const float s = _mm_cvtss_f32(_mm_add_ss(s2, _mm_shuffle_ps(s2, s2, 1)));
    if (!(s <= kMaxExactSquaredNorm))
    {
      return false;
    }
    (*norms)[static_cast<std::size_t>(r)] = s;
  }
  return true;
}

// Dot products of 4 query rows with 2 train rows (cols a multiple of 8), as two vectors of 4: the
// 4 queries against train row 0, and against train row 1.
__attribute__((target("avx2,fma"))) inline void dot4x2(const float* const q[4], const float* t0, const float* t1,
                                                       int cols, __m128* d0, __m128* d1)
{
  __m256 a00 = _mm256_setzero_ps(), a10 = _mm256_setzero_ps(), a20 = _mm256_setzero_ps(), a30 = _mm256_setzero_ps();
  __m256 a01 = _mm256_setzero_ps(), a11 = _mm256_setzero_ps(), a21 = _mm256_setzero_ps(), a31 = _mm256_setzero_ps();
  for (int c = 0; c < cols; c += 8)
  {
    const __m256 v0 = _mm256_loadu_ps(t0 + c);
    const __m256 v1 = _mm256_loadu_ps(t1 + c);
    __m256 x = _mm256_loadu_ps(q[0] + c);
    a00 = _mm256_fmadd_ps(x, v0, a00);
    a01 = _mm256_fmadd_ps(x, v1, a01);
    x = _mm256_loadu_ps(q[1] + c);
    a10 = _mm256_fmadd_ps(x, v0, a10);
    a11 = _mm256_fmadd_ps(x, v1, a11);
    x = _mm256_loadu_ps(q[2] + c);
    a20 = _mm256_fmadd_ps(x, v0, a20);
    a21 = _mm256_fmadd_ps(x, v1, a21);
    x = _mm256_loadu_ps(q[3] + c);
    a30 = _mm256_fmadd_ps(x, v0, a30);
    a31 = _mm256_fmadd_ps(x, v1, a31);
  }
  // hadd(hadd(a0, a1), hadd(a2, a3)) holds the four row sums of the low halves, then of the high ones.
  const __m256 s0 = _mm256_hadd_ps(_mm256_hadd_ps(a00, a10), _mm256_hadd_ps(a20, a30));
  const __m256 s1 = _mm256_hadd_ps(_mm256_hadd_ps(a01, a11), _mm256_hadd_ps(a21, a31));
  *d0 = _mm_add_ps(_mm256_castps256_ps128(s0), _mm256_extractf128_ps(s0, 1));
  *d1 = _mm_add_ps(_mm256_castps256_ps128(s1), _mm256_extractf128_ps(s1, 1));
}

// Every query's k nearest train rows (and, with `reverse`, every train row's nearest query), exact on
// rows that pass exactSquaredNormsAvx2. false = the rows do not qualify (nothing computed).
__attribute__((target("avx2,fma"))) bool nearestAvx2(const cv::Mat& query, const cv::Mat& train, bool reverse,
                                                     Nearest* out)
{
  std::vector<float> qn;
  std::vector<float> tn;
  if (!exactSquaredNormsAvx2(query, &qn) || !exactSquaredNormsAvx2(train, &tn))
  {
    return false;
  }
  const int nq = query.rows;
  const int nt = train.rows;
  const int k = out->k;
  out->index.assign(static_cast<std::size_t>(nq) * k, -1);
  out->dist.assign(static_cast<std::size_t>(nq) * k, FLT_MAX);
  if (reverse)
  {
    out->reverse.assign(static_cast<std::size_t>(nt), -1);
    out->reverse_dist.assign(static_cast<std::size_t>(nt), FLT_MAX);
  }
  // Train rows in blocks that stay in the L1 cache while every query block passes over them; each
  // query still sees the train rows in increasing order, and each train row the queries.
  constexpr int kTrainBlock = 48;
  const __m128 two = _mm_set1_ps(2.0F);
  alignas(16) float d[8];
  for (int t_begin = 0; t_begin < nt; t_begin += kTrainBlock)
  {
    const int t_end = std::min(nt, t_begin + kTrainBlock);
    for (int q_begin = 0; q_begin < nq; q_begin += 4)
    {
      const int q_count = std::min(4, nq - q_begin);
      const float* q[4];
      alignas(16) float qn4[4];
      for (int i = 0; i < 4; ++i)
      {
        const int row = q_begin + std::min(i, q_count - 1);  // a short last block repeats its last row
        q[i] = query.ptr<float>(row);
        qn4[i] = qn[static_cast<std::size_t>(row)];
      }
      const __m128 qnv = _mm_load_ps(qn4);
      for (int j = t_begin; j < t_end; j += 2)
      {
        const int j1 = std::min(j + 1, t_end - 1);  // an odd last row is paired with itself
        __m128 dot0;
        __m128 dot1;
        dot4x2(q, train.ptr<float>(j), train.ptr<float>(j1), train.cols, &dot0, &dot1);
        // |q|^2 + |t|^2 - 2 q.t: exact integers, then the square root as batchDistance takes it.
        const __m128 sq0 =
            _mm_sub_ps(_mm_add_ps(qnv, _mm_set1_ps(tn[static_cast<std::size_t>(j)])), _mm_mul_ps(two, dot0));
        const __m128 sq1 =
            _mm_sub_ps(_mm_add_ps(qnv, _mm_set1_ps(tn[static_cast<std::size_t>(j1)])), _mm_mul_ps(two, dot1));
        _mm_store_ps(d, _mm_sqrt_ps(sq0));
        _mm_store_ps(d + 4, _mm_sqrt_ps(sq1));
        const int pairs = j1 > j ? 2 : 1;
        for (int p = 0; p < pairs; ++p)
        {
          const int jt = j + p;
          for (int i = 0; i < q_count; ++i)
          {
            const std::size_t row = static_cast<std::size_t>(q_begin + i);
            keep(k, jt, d[4 * p + i], &out->index[row * k], &out->dist[row * k]);
            if (reverse)
            {
              keep(1, q_begin + i, d[4 * p + i], &out->reverse[static_cast<std::size_t>(jt)],
                   &out->reverse_dist[static_cast<std::size_t>(jt)]);
            }
          }
        }
      }
    }
  }
  return true;
}
#endif

bool fastShape(const cv::Mat& query, const cv::Mat& train, DescriptorFormat format)
{
#ifdef LOCALIZER_MATCH_AVX2
  return format == DescriptorFormat::kFloat32 && query.type() == CV_32F && train.type() == CV_32F &&
         query.cols == train.cols && query.cols > 0 && query.cols % 8 == 0 && cpuHasAvx2Fma();
#else
  (void)query;
  (void)train;
  (void)format;
  return false;
#endif
}
}  // namespace

std::vector<DescriptorMatch> bruteForceMatchOpenCv(const cv::Mat& query, const cv::Mat& train, DescriptorFormat format,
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

bool bruteForceMatchIsFast(const cv::Mat& query, const cv::Mat& train, DescriptorFormat format)
{
  if (query.empty() || train.empty() || !fastShape(query, train, format))
  {
    return false;
  }
#ifdef LOCALIZER_MATCH_AVX2
  std::vector<float> norms;
  return exactSquaredNormsAvx2(query, &norms) && exactSquaredNormsAvx2(train, &norms);
#else
  return false;
#endif
}

std::vector<DescriptorMatch> bruteForceMatch(const cv::Mat& query, const cv::Mat& train, DescriptorFormat format,
                                             const MatchingParams& params)
{
  std::vector<DescriptorMatch> out;
  if (query.empty() || train.empty())
  {
    return out;
  }
#ifdef LOCALIZER_MATCH_AVX2
  if (fastShape(query, train, format))
  {
    const bool ratio = params.ratio > 0.0 && train.rows >= 2;
    Nearest nearest;
    nearest.k = ratio ? 2 : 1;
    if (nearestAvx2(query, train, params.cross_check, &nearest))
    {
      const int k = nearest.k;
      out.reserve(static_cast<std::size_t>(query.rows));
      for (int r = 0; r < query.rows; ++r)
      {
        const int* index = &nearest.index[static_cast<std::size_t>(r) * k];
        const float* dist = &nearest.dist[static_cast<std::size_t>(r) * k];
        if (index[0] < 0)
        {
          continue;
        }
        if (ratio && index[1] >= 0 && !(dist[0] < params.ratio * dist[1]))
        {
          continue;
        }
        if (params.cross_check && nearest.reverse[static_cast<std::size_t>(index[0])] != r)
        {
          continue;
        }
        out.push_back(DescriptorMatch{r, index[0], dist[0]});
      }
      return out;
    }
  }
#endif
  return bruteForceMatchOpenCv(query, train, format, params);
}

}  // namespace localizer
