#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "sample_calibrations.h"
#include "synthetic_floor.h"
#include "visual_map/map_io.h"

namespace visual_map
{
namespace
{
using test::deg;

std::string tempDir()
{
  char tmpl[] = "/tmp/visual_map_io_XXXXXX";
  const char* d = mkdtemp(tmpl);
  EXPECT_NE(d, nullptr);
  return d;
}

void fill(TextureMap* texture, FeatureMap* features, ElevationMap* elevation, unsigned seed)
{
  const test::SyntheticFloor floor = test::makeFloor(3.0, 3.0, {{0.2, 0.1}}, seed);
  const PinholeCamera cam = PinholeCamera::fromHorizontalFov(176, 144, deg(64.0));
  const FeatureExtractor ex{ExtractorParams()};
  DescriptorLayout layout;
  layout.type = "SIFT";
  layout.cv_type = CV_32F;
  layout.length = 128;
  for (int k = 0; k < 3; ++k)
  {
    const Eigen::Isometry3d T = test::bottomCameraAt(-0.5 + 0.4 * k, -0.2 * k, 0.8, 0.3 * k);
    const cv::Mat img = test::renderFrame(floor, cam, T);
    ASSERT_EQ(texture->insert(img, cam, T), FrameSkip::kNone);
    FrameFeatureSet f;
    ex.extract(img, &f);
    features->update(castToFloor(cam, T, f), layout);
    Eigen::Isometry3d S = Eigen::Isometry3d::Identity();
    S.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
    S.translation() = T.translation();
    elevation->insertRange(S, T.translation().z(), 0.52, 0.0, 6.0);
  }
}

std::vector<Voxel> voxels(const ElevationMap& m)
{
  return m.occupiedVoxels();
}

void expectSameMaps(const TextureMap& ta, const FeatureMap& fa, const ElevationMap& ea, const TextureMap& tb,
                    const FeatureMap& fb, const ElevationMap& eb)
{
  Eigen::Vector2d oa, ob;
  const cv::Mat ma = ta.mosaic(&oa), mb = tb.mosaic(&ob);
  EXPECT_NEAR((oa - ob).norm(), 0.0, 1e-9);
  ASSERT_EQ(ma.size(), mb.size());
  EXPECT_EQ(cv::norm(ma, mb, cv::NORM_INF), 0.0);
  ASSERT_EQ(fa.size(), fb.size());
  EXPECT_EQ(fa.layout(), fb.layout());
  for (std::size_t i = 0; i < fa.size(); ++i)
  {
    const FeatureCell* c = fb.find(fa.cell(i).cell);
    ASSERT_NE(c, nullptr);
    EXPECT_EQ(c->p_world_m, fa.cell(i).p_world_m);
    EXPECT_EQ(c->response, fa.cell(i).response);
    EXPECT_EQ(cv::norm(c->descriptor, fa.cell(i).descriptor, cv::NORM_INF), 0.0);
  }
  const std::vector<Voxel> va = voxels(ea), vb = voxels(eb);
  ASSERT_EQ(va.size(), vb.size());
  for (std::size_t i = 0; i < va.size(); ++i)
  {
    EXPECT_EQ(va[i].centre_m, vb[i].centre_m);
    EXPECT_EQ(va[i].size_m, vb[i].size_m);
  }
}

TEST(MapIo, SaveThenLoadGivesIdenticalMaps)
{
  TextureMap t;
  FeatureMap f;
  ElevationMap e;
  fill(&t, &f, &e, 1);
  ASSERT_GT(f.size(), 50u);
  ASSERT_GT(e.occupiedVoxels().size(), 0u);
  const std::string dir = tempDir() + "/map";
  saveMapDirectory(dir, t, f, e);
  for (const char* name : {kTexturePng, kTextureYaml, kFeatureFile, kElevationFile, kManifestFile})
  {
    EXPECT_TRUE(std::ifstream(dir + "/" + name).good()) << name;
    EXPECT_FALSE(std::ifstream(dir + "/" + name + ".tmp").good()) << name;
  }
  TextureMap t2;
  FeatureMap f2;
  ElevationMap e2;
  const std::string summary = loadMapDirectory(dir, &t2, &f2, &e2);
  EXPECT_NE(summary.find(std::to_string(f.size()) + " feature cells"), std::string::npos) << summary;
  expectSameMaps(t, f, e, t2, f2, e2);

  // The texture YAML is map_server's.
  std::ifstream y(dir + "/" + kTextureYaml);
  const std::string yaml((std::istreambuf_iterator<char>(y)), std::istreambuf_iterator<char>());
  for (const char* key : {"image: texture.png", "resolution:", "origin:", "negate: 0",
                          "occupied_thresh:", "free_thresh:", "frame_id: map"})
    EXPECT_NE(yaml.find(key), std::string::npos) << key;
}

// Saves map A, damages `file` with `damage`, and checks that loading it over map B is refused with
// a message naming the file and that B is untouched.
void expectRefused(const std::string& file, void (*damage)(const std::string& path))
{
  TextureMap ta, tb;
  FeatureMap fa, fb;
  ElevationMap ea, eb;
  fill(&ta, &fa, &ea, 1);
  fill(&tb, &fb, &eb, 2);
  TextureMap tb0 = tb;
  FeatureMap fb0 = fb;
  ElevationMap eb0;
  {
    const std::string d0 = tempDir();
    saveMapDirectory(d0, tb, fb, eb);
    loadMapDirectory(d0, &tb0, &fb0, &eb0);
  }
  const std::string dir = tempDir();
  saveMapDirectory(dir, ta, fa, ea);
  damage(dir + "/" + file);
  try
  {
    loadMapDirectory(dir, &tb, &fb, &eb);
    ADD_FAILURE() << "damaged " << file << " was loaded";
  }
  catch (const MapIoError& e)
  {
    EXPECT_NE(e.file().find(file), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(file), std::string::npos) << e.what();
  }
  expectSameMaps(tb0, fb0, eb0, tb, fb, eb);
}

void truncateHalf(const std::string& path)
{
  std::vector<std::uint8_t> b = readFile(path);
  b.resize(b.size() / 2);
  std::ofstream(path, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(b.data()), b.size());
}

void flipAByte(const std::string& path)
{
  std::vector<std::uint8_t> b = readFile(path);
  b[b.size() * 2 / 3] ^= 0x5a;
  std::ofstream(path, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(b.data()), b.size());
}

void removeFile(const std::string& path)
{
  std::remove(path.c_str());
}

TEST(MapIo, TruncatedFilesAreRefusedAndTheMapKept)
{
  for (const char* f : {kFeatureFile, kTexturePng, kElevationFile, kManifestFile})
    expectRefused(f, truncateHalf);
}

TEST(MapIo, CorruptedFilesAreRefusedAndTheMapKept)
{
  for (const char* f : {kFeatureFile, kTexturePng, kTextureYaml, kElevationFile})
    expectRefused(f, flipAByte);
  expectRefused(kManifestFile, removeFile);
  expectRefused(kFeatureFile, removeFile);
}

TEST(MapIo, FeatureFileChecksVersionChecksumAndSize)
{
  TextureMap t;
  FeatureMap f;
  ElevationMap e;
  fill(&t, &f, &e, 1);
  std::vector<std::uint8_t> bytes = encodeFeatureFile(f);
  FeatureMap g;
  decodeFeatureFile(bytes, "features.vmf", &g);
  EXPECT_EQ(g.size(), f.size());

  auto refusedWith = [&](std::vector<std::uint8_t> b, const std::string& why)
  {
    FeatureMap h;
    h.update({}, f.layout());
    try
    {
      decodeFeatureFile(b, "x/features.vmf", &h);
      ADD_FAILURE() << why;
    }
    catch (const MapIoError& err)
    {
      EXPECT_EQ(err.file(), "x/features.vmf");
      EXPECT_NE(std::string(err.what()).find(why), std::string::npos) << err.what();
    }
    EXPECT_EQ(h.size(), 0u);
  };
  std::vector<std::uint8_t> v2 = bytes;
  v2[8] = 2;  // version 2, checksum then fixed so that only the version is wrong
  const std::uint32_t crc = crc32(v2.data(), v2.size() - 4);
  for (int i = 0; i < 4; ++i)
    v2[v2.size() - 4 + i] = static_cast<std::uint8_t>(crc >> (8 * i));
  refusedWith(v2, "version 2");
  std::vector<std::uint8_t> bad = bytes;
  bad[100] ^= 1;
  refusedWith(bad, "checksum");
  refusedWith(std::vector<std::uint8_t>(bytes.begin(), bytes.begin() + 6), "magic");
  std::vector<std::uint8_t> cut(bytes.begin(), bytes.end() - 50);
  refusedWith(cut, "checksum");
  // CRC-32 check value of "123456789".
  const std::string nine = "123456789";
  EXPECT_EQ(crc32(reinterpret_cast<const std::uint8_t*>(nine.data()), nine.size()), 0xCBF43926u);
}

}  // namespace
}  // namespace visual_map
