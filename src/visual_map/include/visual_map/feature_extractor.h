#ifndef VISUAL_MAP_FEATURE_EXTRACTOR_H
#define VISUAL_MAP_FEATURE_EXTRACTOR_H

#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/features2d.hpp>

namespace visual_map
{
// Which detector/descriptor a frame is described with. SURF (the paper's) is not in the platform's
// OpenCV; SIFT is the closest float descriptor and the default.
enum class DetectorType
{
  kSift,   // 128 float32, compared by L2
  kOrb,    // 32 bytes, compared by Hamming distance
  kAkaze,  // 61 bytes (MLDB), compared by Hamming distance
};

const char* toString(DetectorType type);
// "SIFT", "ORB", "AKAZE" (case-insensitive) -> type; throws std::invalid_argument otherwise.
DetectorType detectorTypeFromString(const std::string& name);

// Parameters of the once-per-frame extraction. validate() throws std::invalid_argument naming the
// bad key.
struct ExtractorParams
{
  DetectorType type = DetectorType::kSift;
  int max_keypoints = 300;                // keypoint budget per frame (the strongest are kept); > 0
  double sift_contrast_threshold = 0.04;  // SIFT contrastThreshold (OpenCV default 0.04); > 0
  // Frame size (width x height, pixels) sift_contrast_threshold is meant for; a smaller frame of P pixels is
  // searched with sift_contrast_threshold x sqrt(P / sift_contrast_reference_pixels), so that a camera with
  // the same field of view but fewer pixels finds about as many keypoints per frame (per m^2 of floor)
  // instead of a third of them (176x144 against 320x240). Larger frames use the threshold as given (never
  // raised). 0 = the threshold as given at every size; >= 0.
  int sift_contrast_reference_pixels = 320 * 240;
  int orb_fast_threshold = 20;     // ORB FAST threshold, grey levels; 1..255
  double akaze_threshold = 0.001;  // AKAZE detector response threshold; > 0
  int mask_border_px = 0;          // keypoints this close to the image border are ignored; >= 0

  void validate() const;
};

// One frame's keypoints (pixels in the raw, distorted image) and their descriptors, one row per
// keypoint: CV_32F for SIFT, CV_8U for the binary descriptors.
struct FrameFeatureSet
{
  DetectorType type = DetectorType::kSift;
  std::vector<cv::KeyPoint> keypoints;
  cv::Mat descriptors;

  bool binary() const
  {
    return type != DetectorType::kSift;
  }
};

// Why an extraction produced nothing; kOk may still give zero keypoints on a featureless frame.
enum class ExtractStatus
{
  kOk,
  kEmptyImage,    // no pixels
  kBadEncoding,   // not 8-bit 1, 3 or 4 channels
  kMaskMismatch,  // a region-of-interest mask of another size than the image
};

const char* toString(ExtractStatus status);

// SIFT / ORB / AKAZE extraction with a keypoint budget and a region-of-interest mask: the mask
// (CV_8U, non-zero = use) combined with mask_border_px. Colour images are converted to grey
// (RGB order, as sensor_msgs rgb8; pass bgr = true for OpenCV's order).
class FeatureExtractor
{
public:
  // Throws std::invalid_argument when params.validate() does.
  explicit FeatureExtractor(const ExtractorParams& params);

  const ExtractorParams& params() const
  {
    return params_;
  }
  // Region of interest in image pixels (CV_8U, non-zero = use); an empty Mat removes it.
  void setMask(const cv::Mat& mask);

  ExtractStatus extract(const cv::Mat& image, FrameFeatureSet* out, bool bgr = false) const;

  // Descriptor elements per row for this detector (128, 32 or 61).
  int descriptorLength() const;

  // SIFT contrast threshold a frame of this size is searched with (see
  // ExtractorParams::sift_contrast_reference_pixels).
  double siftContrastThreshold(const cv::Size& size) const;

private:
  cv::Mat maskFor(const cv::Size& size) const;
  // SIFT's keypoints and descriptors from one scale space (detectAndCompute), cut to the budget as
  // retainBest() cuts detect()'s keypoints (ties can exceed it) with their rows of descriptors; true when
  // they are what detect() then compute() give bit for bit: when at least one kept keypoint lies on the
  // upsampled octave -1 (compute() on given keypoints starts its scale space at octave 0 otherwise).
  // Otherwise *keypoints holds the kept keypoints, for compute() to describe.
  bool sameInOnePass(cv::Feature2D& detector, const cv::Mat& grey, const cv::Mat& mask,
                     std::vector<cv::KeyPoint>* keypoints, cv::Mat* descriptors) const;
  // The detector for frames of this size: detector_, or for SIFT with a scaled threshold one made for the
  // size (kept while the frames keep that size). Like OpenCV's detectors, not for concurrent calls.
  cv::Feature2D& detectorFor(const cv::Size& size) const;

  ExtractorParams params_;
  cv::Ptr<cv::Feature2D> detector_;
  mutable cv::Size sized_for_;
  mutable cv::Ptr<cv::Feature2D> sized_detector_;
  cv::Mat mask_;
};

}  // namespace visual_map

#endif  // VISUAL_MAP_FEATURE_EXTRACTOR_H
