#include <cstring>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "localizer/descriptor_matching.h"
#include "localizer/feature_map.h"
#include "synthetic_floor.h"

namespace localizer
{
namespace
{
cv::Mat floatRows(const std::vector<float>& firsts, int width = 4)
{
  cv::Mat m(static_cast<int>(firsts.size()), width, CV_32F, cv::Scalar(0.0F));
  for (std::size_t i = 0; i < firsts.size(); ++i)
  {
    m.at<float>(static_cast<int>(i), 0) = firsts[i];
  }
  return m;
}

TEST(FeatureMap, WindowReturnsExactlyTheCellsInsideTheSquare)
{
  FeatureMap map(1.0);
  std::vector<Eigen::Vector2i> cells;
  std::vector<Eigen::Vector2d> positions;
  std::vector<float> responses;
  std::vector<float> firsts;
  for (int x = -30; x <= 30; ++x)
  {
    for (int y = -30; y <= 30; ++y)
    {
      cells.emplace_back(x, y);
      positions.emplace_back(0.1 * x, 0.1 * y);
      responses.push_back(1.0F);
      firsts.push_back(static_cast<float>(cells.size()));
    }
  }
  std::string why;
  ASSERT_TRUE(map.upsert(DescriptorFormat::kFloat32, 0.1, cells, positions, responses, floatRows(firsts), &why)) << why;
  EXPECT_EQ(map.size(), 61u * 61u);

  const FloorFeatures w = map.window(Eigen::Vector2d(1.0, -0.5), 0.45);
  // x in [0.55, 1.45] -> 0.6 .. 1.4 (9 cells); y in [-0.95, -0.05] -> -0.9 .. -0.1 (9 cells).
  EXPECT_EQ(w.size(), 81u);
  ASSERT_EQ(w.descriptors.rows, 81);
  for (std::size_t i = 0; i < w.size(); ++i)
  {
    EXPECT_LE(std::abs(w.p_map_m[i].x() - 1.0), 0.45 + 1e-9);
    EXPECT_LE(std::abs(w.p_map_m[i].y() + 0.5), 0.45 + 1e-9);
    // The descriptor row travels with its position.
    EXPECT_EQ(w.descriptors.at<float>(static_cast<int>(i), 0), firsts[static_cast<std::size_t>(w.cell_ids[i])]);
  }
  EXPECT_EQ(map.window(Eigen::Vector2d(50.0, 50.0), 1.0).size(), 0u);
  EXPECT_EQ(map.window(Eigen::Vector2d(0.0, 0.0), 100.0).size(), map.size());
}

TEST(FeatureMap, UpsertReplacesACellAndMovesItsBucket)
{
  FeatureMap map(1.0);
  std::string why;
  ASSERT_TRUE(map.upsert(DescriptorFormat::kFloat32, 0.1, {Eigen::Vector2i(5, 5)}, {Eigen::Vector2d(0.5, 0.5)}, {1.0F},
                         floatRows({1.0F}), &why));
  const auto v = map.version();
  ASSERT_TRUE(map.upsert(DescriptorFormat::kFloat32, 0.1, {Eigen::Vector2i(5, 5)}, {Eigen::Vector2d(2.5, 0.5)}, {2.0F},
                         floatRows({7.0F}), &why));
  EXPECT_GT(map.version(), v);
  EXPECT_EQ(map.size(), 1u);
  EXPECT_EQ(map.window(Eigen::Vector2d(0.5, 0.5), 0.2).size(), 0u);
  const FloorFeatures w = map.window(Eigen::Vector2d(2.5, 0.5), 0.2);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_EQ(w.descriptors.at<float>(0, 0), 7.0F);
}

TEST(FeatureMap, WindowCanKeepOnlyCellsMappedBeforeATime)
{
  FeatureMap map(1.0);
  std::string why;
  ASSERT_TRUE(map.upsert(DescriptorFormat::kFloat32, 0.1, {Eigen::Vector2i(0, 0)}, {Eigen::Vector2d(0.05, 0.05)},
                         {1.0F}, floatRows({1.0F}), &why, 10.0));
  ASSERT_TRUE(map.upsert(DescriptorFormat::kFloat32, 0.1, {Eigen::Vector2i(1, 0)}, {Eigen::Vector2d(0.15, 0.05)},
                         {1.0F}, floatRows({2.0F}), &why, 20.0));
  // Unknown stamp (a map from a file): counts as old.
  ASSERT_TRUE(map.upsert(DescriptorFormat::kFloat32, 0.1, {Eigen::Vector2i(2, 0)}, {Eigen::Vector2d(0.25, 0.05)},
                         {1.0F}, floatRows({3.0F}), &why));
  const Eigen::Vector2d c(0.15, 0.05);
  EXPECT_EQ(map.window(c, 0.2).size(), 3u);
  EXPECT_EQ(map.window(c, 0.2, 15.0).size(), 2u);  // the cell mapped at 20 s is left out
  EXPECT_EQ(map.window(c, 0.2, 10.0).size(), 1u);  // only the one of unknown age
  // A snapshot re-sending an unchanged cell later does not make it new; a moved cell is new.
  ASSERT_TRUE(map.upsert(DescriptorFormat::kFloat32, 0.1, {Eigen::Vector2i(0, 0)}, {Eigen::Vector2d(0.05, 0.05)},
                         {1.0F}, floatRows({1.0F}), &why, 30.0));
  EXPECT_EQ(map.window(c, 0.2, 15.0).size(), 2u);
  ASSERT_TRUE(map.upsert(DescriptorFormat::kFloat32, 0.1, {Eigen::Vector2i(0, 0)}, {Eigen::Vector2d(0.06, 0.05)},
                         {1.0F}, floatRows({1.0F}), &why, 30.0));
  EXPECT_EQ(map.window(c, 0.2, 15.0).size(), 1u);
}

TEST(FeatureMap, RefusesInconsistentCellsAndKeepsWhatItHad)
{
  FeatureMap map;
  std::string why;
  ASSERT_TRUE(map.upsert(DescriptorFormat::kFloat32, 0.1, {Eigen::Vector2i(0, 0)}, {Eigen::Vector2d(0, 0)}, {1.0F},
                         floatRows({1.0F}), &why));
  // Wrong width, wrong format, counts that disagree, NaN position, NaN descriptor, other cell size.
  EXPECT_FALSE(map.upsert(DescriptorFormat::kFloat32, 0.1, {Eigen::Vector2i(1, 0)}, {Eigen::Vector2d(0.1, 0)}, {1.0F},
                          floatRows({1.0F}, 8), &why));
  EXPECT_NE(why.find("disagree"), std::string::npos) << why;
  cv::Mat bytes(1, 4, CV_8U, cv::Scalar(1));
  EXPECT_FALSE(map.upsert(DescriptorFormat::kBinary, 0.1, {Eigen::Vector2i(1, 0)}, {Eigen::Vector2d(0.1, 0)}, {1.0F},
                          bytes, &why));
  EXPECT_FALSE(map.upsert(DescriptorFormat::kFloat32, 0.1, {Eigen::Vector2i(1, 0), Eigen::Vector2i(2, 0)},
                          {Eigen::Vector2d(0.1, 0)}, {1.0F}, floatRows({1.0F}), &why));
  EXPECT_FALSE(map.upsert(DescriptorFormat::kFloat32, 0.1, {Eigen::Vector2i(1, 0)}, {Eigen::Vector2d(std::nan(""), 0)},
                          {1.0F}, floatRows({1.0F}), &why));
  EXPECT_FALSE(map.upsert(DescriptorFormat::kFloat32, 0.1, {Eigen::Vector2i(1, 0)}, {Eigen::Vector2d(0.1, 0)}, {1.0F},
                          floatRows({std::nanf("")}), &why));
  EXPECT_FALSE(map.upsert(DescriptorFormat::kFloat32, 0.2, {Eigen::Vector2i(1, 0)}, {Eigen::Vector2d(0.1, 0)}, {1.0F},
                          floatRows({1.0F}), &why));
  EXPECT_EQ(map.size(), 1u);
  map.clear();
  EXPECT_TRUE(map.upsert(DescriptorFormat::kBinary, 0.1, {Eigen::Vector2i(1, 0)}, {Eigen::Vector2d(0.1, 0)}, {1.0F},
                         bytes, &why))
      << why;
}

TEST(DescriptorMatching, NearestNeighbourRatioAndCrossCheck)
{
  // Train rows: 0, 10, 10.5 (first element); queries: 0.1 (clear), 10.2 and 9.0 (ambiguous).
  const cv::Mat train = floatRows({0.0F, 10.0F, 10.5F});
  const cv::Mat query = floatRows({0.1F, 10.2F, 9.0F});
  const std::vector<DescriptorMatch> plain = bruteForceMatch(query, train, DescriptorFormat::kFloat32, {});
  ASSERT_EQ(plain.size(), 3u);
  EXPECT_EQ(plain[0].train, 0);
  EXPECT_EQ(plain[1].train, 1);
  EXPECT_EQ(plain[2].train, 1);  // many-to-one is allowed (eq. 11)
  EXPECT_NEAR(plain[0].distance, 0.1F, 1e-6F);

  MatchingParams ratio;
  ratio.ratio = 0.6;  // 0.2 / 0.3 and 1.0 / 1.5 fail it, 0.1 / 9.9 passes
  const std::vector<DescriptorMatch> r = bruteForceMatch(query, train, DescriptorFormat::kFloat32, ratio);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0].query, 0);

  MatchingParams cross;
  cross.cross_check = true;
  const std::vector<DescriptorMatch> c = bruteForceMatch(query, train, DescriptorFormat::kFloat32, cross);
  // Train 1's nearest query is 10.2 (row 1); 9.0 loses it.
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c[0].query, 0);
  EXPECT_EQ(c[1].query, 1);

  cv::Mat bq(1, 4, CV_8U, cv::Scalar(0xFF));
  cv::Mat bt(2, 4, CV_8U, cv::Scalar(0x00));
  bt.at<uint8_t>(1, 0) = 0xFF;
  const std::vector<DescriptorMatch> h = bruteForceMatch(bq, bt, DescriptorFormat::kBinary, {});
  ASSERT_EQ(h.size(), 1u);
  EXPECT_EQ(h[0].train, 1);
  EXPECT_EQ(h[0].distance, 24.0F);  // Hamming bits
}

// bruteForceMatch's fast path must give cv::BFMatcher's matches bit for bit: same rows, same
// float distances, same ties, same ratio-test and cross-check decisions.
void expectSameAsOpenCv(const cv::Mat& query, const cv::Mat& train, const std::string& what)
{
  for (double ratio : {0.0, 0.8, 0.95})
  {
    for (bool cross : {false, true})
    {
      MatchingParams p;
      p.ratio = ratio;
      p.cross_check = cross;
      const std::vector<DescriptorMatch> fast = bruteForceMatch(query, train, DescriptorFormat::kFloat32, p);
      const std::vector<DescriptorMatch> ref = bruteForceMatchOpenCv(query, train, DescriptorFormat::kFloat32, p);
      ASSERT_EQ(fast.size(), ref.size()) << what << " ratio " << ratio << " cross " << cross;
      for (std::size_t i = 0; i < fast.size(); ++i)
      {
        ASSERT_EQ(fast[i].query, ref[i].query) << what << " match " << i;
        ASSERT_EQ(fast[i].train, ref[i].train) << what << " match " << i;
        ASSERT_EQ(std::memcmp(&fast[i].distance, &ref[i].distance, sizeof(float)), 0)
            << what << " match " << i << ": " << fast[i].distance << " vs " << ref[i].distance;
      }
    }
  }
}

bool cpuHasAvx2Fma()
{
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
  return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
#else
  return false;
#endif
}

TEST(DescriptorMatching, FastPathGivesOpenCvsMatchesBitForBit)
{
  // Real SIFT descriptors: two overlapping views of a drawn floor, and every prefix size up to 9 rows
  // (the kernel's short blocks of 4 queries and 2 train rows).
  const synthetic::Floor floor =
      synthetic::Floor::generate(Eigen::Vector2d(-1.5, -1.5), Eigen::Vector2d(1.5, 1.5), 0.005, 3);
  const synthetic::Renderer renderer(floor, synthetic::intrinsics(320, 240));
  synthetic::DronePose a;
  synthetic::DronePose b;
  b.p_m = Eigen::Vector3d(0.15, -0.1, 0.85);
  b.yaw_rad = 0.3;
  const cv::Mat qa = synthetic::extract(renderer.render(a), synthetic::Detector::kSift, 300).descriptors;
  const cv::Mat tb = synthetic::extract(renderer.render(b), synthetic::Detector::kSift, 300).descriptors;
  ASSERT_GT(qa.rows, 50);
  ASSERT_GT(tb.rows, 50);
  EXPECT_EQ(bruteForceMatchIsFast(qa, tb, DescriptorFormat::kFloat32), cpuHasAvx2Fma());
  expectSameAsOpenCv(qa, tb, "sift");
  for (int nq = 1; nq <= 9; ++nq)
  {
    for (int nt = 1; nt <= 9; ++nt)
    {
      expectSameAsOpenCv(qa.rowRange(0, nq), tb.rowRange(0, nt),
                         "sift " + std::to_string(nq) + "x" + std::to_string(nt));
    }
  }

  // Ties: rows drawn from a few patterns (many equal distances, duplicate rows), and integers up to
  // 255 whose squared norms come near the bound 2^22.
  std::mt19937 rng(5);
  cv::Mat patterns(6, 128, CV_32F);
  cv::randu(patterns, 0, 4);
  patterns.convertTo(patterns, CV_32S);
  patterns.convertTo(patterns, CV_32F);
  cv::Mat tq(37, 128, CV_32F);
  cv::Mat tt(83, 128, CV_32F);
  for (cv::Mat* m : {&tq, &tt})
  {
    for (int r = 0; r < m->rows; ++r)
    {
      patterns.row(static_cast<int>(rng() % 6)).copyTo(m->row(r));
    }
  }
  expectSameAsOpenCv(tq, tt, "ties");
  cv::Mat bq(21, 128, CV_32F);
  cv::Mat bt(45, 128, CV_32F);
  cv::randu(bq, 0, 256);
  cv::randu(bt, 0, 256);
  bq.convertTo(bq, CV_8U);
  bt.convertTo(bt, CV_8U);
  bq.convertTo(bq, CV_32F);
  bt.convertTo(bt, CV_32F);
  EXPECT_EQ(bruteForceMatchIsFast(bq, bt, DescriptorFormat::kFloat32), cpuHasAvx2Fma());
  expectSameAsOpenCv(bq, bt, "large");

  // Rows the fast path cannot take exactly go to cv::BFMatcher: a fractional value, a norm above 2^22.
  cv::Mat fractional = bq.clone();
  fractional.at<float>(3, 7) += 0.5F;
  EXPECT_FALSE(bruteForceMatchIsFast(fractional, bt, DescriptorFormat::kFloat32));
  expectSameAsOpenCv(fractional, bt, "fractional");
  const cv::Mat huge(4, 128, CV_32F, cv::Scalar(255.0F));
  EXPECT_FALSE(bruteForceMatchIsFast(bq, huge, DescriptorFormat::kFloat32));
  expectSameAsOpenCv(bq, huge, "huge");
}

}  // namespace
}  // namespace localizer
