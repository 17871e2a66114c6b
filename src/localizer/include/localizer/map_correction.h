#ifndef LOCALIZER_MAP_CORRECTION_H
#define LOCALIZER_MAP_CORRECTION_H

#include <cstddef>
#include <map>
#include <vector>

#include <Eigen/Core>

#include "localizer/feature_map.h"
#include "localizer/localizer.h"
#include "localizer/map_correction_params.h"

namespace localizer
{
// One per localizer and map. Not thread-safe.
class MapCorrector
{
public:
  // Throws std::invalid_argument when params.validate() does.
  explicit MapCorrector(const MapCorrectionParams& params);

  // A frame the localizer processed: its stamp, the estimate it was cast with (the pose the mapper
  // casts the same frame's cells with), and the outcome (its fix, inliers and their map rows) against
  // `map`, whose cells this may move. Call after Localizer::process(), before the frame's own cells
  // are merged into the map.
  MapCorrectionStep observe(double stamp_s, const PoseEstimate& estimate, const LocalizationOutcome& outcome,
                            FeatureMap* map);

  // Optimizes the graph as it is and moves the map's cells (observe() does this after loop closures).
  MapCorrectionStep optimizeAndApply(FeatureMap* map);

  std::size_t nodes() const
  {
    return nodes_.size();
  }
  std::size_t loopEdges() const
  {
    return loop_edges_;
  }
  std::size_t optimizations() const
  {
    return optimizations_;
  }
  // Optimizations refused by max_cell_move_m.
  std::size_t refusedOptimizations() const
  {
    return refused_;
  }
  bool frozen() const
  {
    return frozen_;
  }
  // The graph's current pose of the node at this stamp (false when there is none).
  bool pose(double stamp_s, Pose2d* pose) const;
  void reset();

private:
  struct Node
  {
    double stamp_s = 0.0;
    Eigen::Vector3d mapped = Eigen::Vector3d::Zero();   // pose its cells were cast with
    Eigen::Vector3d applied = Eigen::Vector3d::Zero();  // pose its cells are placed with now
    Eigen::Vector3d x = Eigen::Vector3d::Zero();        // graph state
  };
  struct Edge
  {
    int from = 0;  // anchor / earlier node
    int to = 0;
    Eigen::Vector3d z = Eigen::Vector3d::Zero();  // pose of `to` in the frame of `from`
    Eigen::Matrix3d information = Eigen::Matrix3d::Identity();
    bool robust = false;
    bool loop = false;  // a loop closure's edge (dropped when its optimization is refused)
  };

  double chi2() const;
  int nodeAt(double stamp_s) const;

  MapCorrectionParams params_;
  std::vector<Node> nodes_;
  std::vector<Edge> edges_;
  std::map<double, int> node_of_stamp_;
  std::size_t last_map_size_ = 0;
  double last_growth_s_ = 0.0;
  bool growing_seen_ = false;
  bool frozen_ = false;
  bool pending_loop_ = false;
  double last_optimize_s_ = -1e300;
  Eigen::Vector3d last_out_ = Eigen::Vector3d::Zero();  // expected EKF pose after the last node's fix
  std::size_t loop_edges_ = 0;
  std::size_t optimizations_ = 0;
  std::size_t refused_ = 0;
  std::size_t edges_applied_ = 0;  // edges_.size() at the last applied optimization
};

}  // namespace localizer

#endif  // LOCALIZER_MAP_CORRECTION_H
