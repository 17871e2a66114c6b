#ifndef VISUAL_MAP_MAP_IO_H
#define VISUAL_MAP_MAP_IO_H

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "visual_map/elevation_map.h"
#include "visual_map/feature_map.h"
#include "visual_map/texture_map.h"

namespace visual_map
{
// A map file that cannot be written or read; file() names it, what() says why.
class MapIoError : public std::runtime_error
{
public:
  MapIoError(const std::string& file, const std::string& why) : std::runtime_error(file + ": " + why), file_(file) {}
  const std::string& file() const
  {
    return file_;
  }

private:
  std::string file_;
};

// The files of a map directory (docs/ARCHITECTURE.md, "Map directory").
constexpr const char* kTexturePng = "texture.png";
constexpr const char* kTextureYaml = "texture.yaml";
constexpr const char* kFeatureFile = "features.vmf";
constexpr const char* kElevationFile = "elevation.bt";
constexpr const char* kManifestFile = "manifest.yaml";

// Version of features.vmf and of manifest.yaml this code writes and reads.
constexpr std::uint32_t kFeatureFileVersion = 1;
constexpr int kManifestVersion = 1;

// CRC-32 (IEEE 802.3, the polynomial of zlib and PNG) of a byte range.
std::uint32_t crc32(const std::uint8_t* data, std::size_t size, std::uint32_t crc = 0);

// features.vmf: the feature map as bytes, little-endian throughout (documented in
// src/visual_map/README.md, "features.vmf"):
//   "VMAPFEAT" | u32 version | f64 cell_size_m | u8 format (0 float32, 1 binary) | u8[3] zero |
//   u32 descriptor_length | u32 name_length | name (ASCII) | u64 cell_count |
//   cell_count x { i32 cell_x | i32 cell_y | f64 x_m | f64 y_m | f32 response | descriptor } |
//   u32 CRC-32 of every preceding byte.
std::vector<std::uint8_t> encodeFeatureFile(const FeatureMap& map);
// Throws MapIoError naming `file` on a wrong magic or version, a truncated or over-long file, a
// checksum mismatch or invalid cells; *map is replaced only on success (taking the file's cell size).
void decodeFeatureFile(const std::vector<std::uint8_t>& bytes, const std::string& file, FeatureMap* map);

// Writes texture.png (RGBA, transparent where unmapped) + texture.yaml (map_server's keys plus
// frame_id, format_version), features.vmf, elevation.bt and manifest.yaml (size and CRC-32 of
// every file) into `directory` (created if missing). Every file goes to a temporary name first and
// is renamed into place, the manifest last. An empty texture map writes no texture files. Throws
// MapIoError naming the file that failed.
void saveMapDirectory(const std::string& directory, const TextureMap& texture, const FeatureMap& features,
                      const ElevationMap& elevation);

// Reads a directory written by saveMapDirectory(): verifies every file against the manifest, then
// parses all of them into new maps, and replaces *texture, *features and *elevation only when all
// succeeded (each takes the resolution stored in its file). Any of the three may be nullptr (not
// loaded). Throws MapIoError naming the file at fault; the maps passed in are then unchanged.
// Returns a one-line summary of what was loaded.
std::string loadMapDirectory(const std::string& directory, TextureMap* texture, FeatureMap* features,
                             ElevationMap* elevation);

// Atomic write of a whole file: `path`.tmp, flushed, then renamed onto `path`. Throws MapIoError.
void writeFileAtomically(const std::string& path, const std::vector<std::uint8_t>& bytes);
// Whole file; throws MapIoError when it cannot be read.
std::vector<std::uint8_t> readFile(const std::string& path);

}  // namespace visual_map

#endif  // VISUAL_MAP_MAP_IO_H
