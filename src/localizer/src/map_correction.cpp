#include "localizer/map_correction.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <unordered_map>

#include <Eigen/Dense>
#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

namespace localizer
{
namespace
{
double wrap(double a)
{
  return std::atan2(std::sin(a), std::cos(a));
}

Eigen::Matrix2d rot(double yaw)
{
  const double c = std::cos(yaw);
  const double s = std::sin(yaw);
  Eigen::Matrix2d R;
  R << c, -s, s, c;
  return R;
}

// Pose of b in the frame of a.
Eigen::Vector3d relative(const Eigen::Vector3d& a, const Eigen::Vector3d& b)
{
  const Eigen::Vector2d d = rot(a.z()).transpose() * (b.head<2>() - a.head<2>());
  return Eigen::Vector3d(d.x(), d.y(), wrap(b.z() - a.z()));
}

// Residual of an edge (pose of `to` in `from`'s frame against z) and its Jacobians.
Eigen::Vector3d residual(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& z,
                         Eigen::Matrix3d* Ja = nullptr, Eigen::Matrix3d* Jb = nullptr)
{
  const Eigen::Matrix2d Rt = rot(a.z()).transpose();
  const Eigen::Vector2d d = b.head<2>() - a.head<2>();
  Eigen::Vector3d e;
  e.head<2>() = Rt * d - z.head<2>();
  e.z() = wrap(b.z() - a.z() - z.z());
  if (Ja != nullptr && Jb != nullptr)
  {
    const double c = std::cos(a.z());
    const double s = std::sin(a.z());
    Eigen::Matrix2d dRt;
    dRt << -s, c, -c, -s;
    Ja->setZero();
    Jb->setZero();
    Ja->topLeftCorner<2, 2>() = -Rt;
    Ja->block<2, 1>(0, 2) = dRt * d;
    (*Ja)(2, 2) = -1.0;
    Jb->topLeftCorner<2, 2>() = Rt;
    (*Jb)(2, 2) = 1.0;
  }
  return e;
}

Eigen::Vector3d toVec(const Pose2d& p)
{
  return Eigen::Vector3d(p.x_m, p.y_m, p.yaw_rad);
}

}  // namespace

void declareParams(ardrone_common::ParamSchema& s, MapCorrectionParams& p)
{
  s.add("map_correction/enabled", p.enabled).doc("refined: correct the map being built after loop closures");
  s.add("map_correction/loop_min_age_s", p.loop_min_age_s)
      .unit("s")
      .above(0.0)
      .doc("a fix on cells mapped this long before the frame closes a loop");
  s.add("map_correction/mapping_idle_s", p.mapping_idle_s)
      .unit("s")
      .above(0.0)
      .doc("map not grown for this long: mapping over, the graph frozen");
  s.add("map_correction/odom_sigma_xy_m_per_s", p.odom_sigma_xy_m_per_s)
      .unit("m/s")
      .above(0.0)
      .doc("odometry edge: x, y sigma per second between frames");
  s.add("map_correction/odom_sigma_yaw_rad_per_s", p.odom_sigma_yaw_rad_per_s)
      .unit("rad/s")
      .above(0.0)
      .doc("odometry edge: yaw sigma per second between frames");
  s.add("map_correction/odom_min_sigma_xy_m", p.odom_min_sigma_xy_m).unit("m").above(0.0).doc("odometry xy floor");
  s.add("map_correction/odom_min_sigma_yaw_rad", p.odom_min_sigma_yaw_rad)
      .unit("rad")
      .above(0.0)
      .doc("odometry yaw floor");
  s.add("map_correction/fix_sigma_scale", p.fix_sigma_scale).above(0.0).doc("fix edges' sigma multiplied by this");
  s.add("map_correction/huber_k", p.huber_k).above(0.0).doc("Huber threshold of fix edges (sigmas)");
  s.add("map_correction/loop_gate_m", p.loop_gate_m).unit("m").above(0.0).doc("loop edges farther off: refused");
  s.add("map_correction/loop_gate_rad", p.loop_gate_rad).unit("rad").above(0.0).doc("same, yaw");
  s.add("map_correction/optimize_period_s", p.optimize_period_s)
      .unit("s")
      .min(0.0)
      .doc("at most one optimization per this much frame time");
  s.add("map_correction/iterations", p.iterations).min(1).doc("Gauss-Newton iterations per optimization");
  s.add("map_correction/max_nodes", p.max_nodes).min(2).doc("graph frozen beyond this many frames");
  s.add("map_correction/tracking_edges", p.tracking_edges).doc("fixes on recent cells as graph edges too");
  s.add("map_correction/loop_yaw", p.loop_yaw).doc("loop edges use the fix's yaw (else x, y only)");
  s.add("map_correction/max_cell_move_m", p.max_cell_move_m)
      .unit("m")
      .min(0.0)
      .doc("an optimization moving a cell further is refused; 0 = off");
}

void MapCorrectionParams::validate() const
{
  MapCorrectionParams copy = *this;
  ardrone_common::ParamSchema schema("localizer parameters");
  declareParams(schema, copy);
  schema.check();
}

MapCorrector::MapCorrector(const MapCorrectionParams& params) : params_(params)
{
  params_.validate();
}

void MapCorrector::reset()
{
  nodes_.clear();
  edges_.clear();
  node_of_stamp_.clear();
  last_map_size_ = 0;
  last_growth_s_ = 0.0;
  growing_seen_ = false;
  frozen_ = false;
  pending_loop_ = false;
  last_optimize_s_ = -1e300;
  loop_edges_ = 0;
  optimizations_ = 0;
  refused_ = 0;
  edges_applied_ = 0;
}

int MapCorrector::nodeAt(double stamp_s) const
{
  if (!std::isfinite(stamp_s))
  {
    return -1;
  }
  auto it = node_of_stamp_.lower_bound(stamp_s - 1e-6);
  if (it == node_of_stamp_.end() || std::abs(it->first - stamp_s) > 1e-6)
  {
    return -1;
  }
  return it->second;
}

bool MapCorrector::pose(double stamp_s, Pose2d* pose) const
{
  const int i = nodeAt(stamp_s);
  if (i < 0)
  {
    return false;
  }
  pose->x_m = nodes_[i].x.x();
  pose->y_m = nodes_[i].x.y();
  pose->yaw_rad = nodes_[i].x.z();
  return true;
}

MapCorrectionStep MapCorrector::observe(double stamp_s, const PoseEstimate& estimate,
                                        const LocalizationOutcome& outcome, FeatureMap* map)
{
  MapCorrectionStep step;
  if (!params_.enabled || frozen_ || map == nullptr || !std::isfinite(stamp_s))
  {
    return step;
  }
  if (!nodes_.empty() && stamp_s <= nodes_.back().stamp_s)
  {
    return step;  // out of order: the localizer refused it too
  }
  if (map->size() > last_map_size_)
  {
    last_growth_s_ = stamp_s;
    growing_seen_ = true;
  }
  last_map_size_ = map->size();
  if (growing_seen_ && stamp_s - last_growth_s_ > params_.mapping_idle_s)
  {
    // Mapping is over: the last corrections go in, then the graph and the map stay as they are.
    if (pending_loop_)
    {
      step = optimizeAndApply(map);
    }
    frozen_ = true;
    return step;
  }
  if (static_cast<int>(nodes_.size()) >= params_.max_nodes)
  {
    frozen_ = true;
    return step;
  }
  const Eigen::Vector3d P(estimate.p_map_base_m.x(), estimate.p_map_base_m.y(), estimate.yaw_rad);
  if (!P.allFinite())
  {
    return step;
  }
  if (!growing_seen_)
  {
    // Nothing mapped yet: only the latest frame matters (it may be the one whose cells come next).
    nodes_.clear();
    edges_.clear();
    node_of_stamp_.clear();
  }

  Node n;
  n.stamp_s = stamp_s;
  n.mapped = P;
  n.applied = P;
  n.x = P;  // the EKF localizes against the map as placed now
  const int k = static_cast<int>(nodes_.size());
  if (k > 0)
  {
    Edge odo;
    odo.from = k - 1;
    odo.to = k;
    odo.z = relative(last_out_, P);
    const double dt = stamp_s - nodes_.back().stamp_s;
    const double sxy = params_.odom_min_sigma_xy_m + params_.odom_sigma_xy_m_per_s * dt;
    const double syaw = params_.odom_min_sigma_yaw_rad + params_.odom_sigma_yaw_rad_per_s * dt;
    odo.information = Eigen::Vector3d(1.0 / (sxy * sxy), 1.0 / (sxy * sxy), 1.0 / (syaw * syaw)).asDiagonal();
    edges_.push_back(odo);
  }
  nodes_.push_back(n);
  node_of_stamp_[stamp_s] = k;
  step.node_added = true;
  last_out_ = P;

  bool loop_now = false;
  if (outcome.fix() && outcome.covariance.allFinite())
  {
    // The anchor: the node that mapped most of the inlier cells.
    std::unordered_map<int, int> votes;
    for (std::size_t i = 0; i < outcome.inlier.size() && i < outcome.pair_map_row.size(); ++i)
    {
      const int row = outcome.pair_map_row[i];
      if (!outcome.inlier[i] || row < 0 || static_cast<std::size_t>(row) >= map->size())
      {
        continue;
      }
      const int owner = nodeAt(map->stamp(static_cast<std::size_t>(row)));
      if (owner >= 0 && owner < k)
      {
        ++votes[owner];
      }
    }
    int anchor = -1;
    int best = 0;
    for (const auto& [node, count] : votes)
    {
      if (count > best || (count == best && node < anchor))
      {
        best = count;
        anchor = node;
      }
    }
    const Eigen::Vector3d F = toVec(outcome.corrected);
    const Eigen::Matrix3d& C = outcome.covariance;
    const bool yaw_measured = C(2, 2) < 0.1 * kUnmeasuredVariance;
    const bool loop_candidate = anchor >= 0 && stamp_s - nodes_[anchor].stamp_s >= params_.loop_min_age_s;
    // The graph's edge uses the fix's yaw unless loop_yaw is off for a loop closure.
    const bool edge_yaw = yaw_measured && (params_.loop_yaw || !loop_candidate);
    // The fix's edge is in the graph: the EKF's jump on it (its gain on (x, y, yaw)) is not odometry,
    // the next odometry edge starts from the pose the EKF is expected to have made of it.
    auto takeFix = [&]()
    {
      Eigen::Matrix3d Cm = C;
      if (!yaw_measured)
      {
        Cm.row(2).setZero();
        Cm.col(2).setZero();
        Cm(2, 2) = kUnmeasuredVariance;
      }
      const Eigen::Matrix3d S = estimate.covariance + Cm;
      const Eigen::Matrix3d K = estimate.covariance * S.inverse();
      Eigen::Vector3d innov = F - P;
      innov.z() = wrap(innov.z());
      if (K.allFinite())
      {
        last_out_ = P + K * innov;
        last_out_.z() = wrap(last_out_.z());
      }
    };
    if (anchor >= 0)
    {
      const Node& a = nodes_[anchor];
      Edge e;
      e.from = anchor;
      e.to = k;
      e.z = relative(a.applied, F);
      e.robust = true;
      const Eigen::Matrix2d Rt = rot(a.applied.z()).transpose();
      const double s2 = params_.fix_sigma_scale * params_.fix_sigma_scale;
      Eigen::Matrix3d Ca = Eigen::Matrix3d::Zero();
      Ca.topLeftCorner<2, 2>() = Rt * C.topLeftCorner<2, 2>() * Rt.transpose() * s2;
      if (edge_yaw)
      {
        Ca.block<2, 1>(0, 2) = Rt * C.block<2, 1>(0, 2) * s2;
        Ca.block<1, 2>(2, 0) = Ca.block<2, 1>(0, 2).transpose();
        Ca(2, 2) = C(2, 2) * s2;
        e.information = Ca.inverse();
      }
      else
      {
        e.information.setZero();
        e.information.topLeftCorner<2, 2>() = Ca.topLeftCorner<2, 2>().inverse();
      }
      if (e.information.allFinite())
      {
        const bool loop = stamp_s - a.stamp_s >= params_.loop_min_age_s;
        if (loop)
        {
          // Gate against the graph's own estimate of this frame relative to the anchor.
          const Eigen::Vector3d r = residual(a.x, nodes_[k].x, e.z);
          if (r.head<2>().norm() > params_.loop_gate_m || (edge_yaw && std::abs(r.z()) > params_.loop_gate_rad))
          {
            step.loop_refused = true;
          }
          else
          {
            e.loop = true;
            edges_.push_back(e);
            ++loop_edges_;
            step.loop = true;
            takeFix();
            loop_now = true;
            pending_loop_ = true;
          }
        }
        else if (params_.tracking_edges)
        {
          edges_.push_back(e);
          takeFix();
        }
      }
    }
  }
  if (pending_loop_ && (!loop_now || stamp_s - last_optimize_s_ >= params_.optimize_period_s))
  {
    const MapCorrectionStep o = optimizeAndApply(map);
    step.optimized = o.optimized;
    step.refused = o.refused;
    step.cells_moved = o.cells_moved;
    step.max_cell_move_m = o.max_cell_move_m;
    step.chi2_before = o.chi2_before;
    step.chi2_after = o.chi2_after;
    last_optimize_s_ = stamp_s;
  }
  return step;
}

double MapCorrector::chi2() const
{
  double sum = 0.0;
  for (const Edge& e : edges_)
  {
    const Eigen::Vector3d r = residual(nodes_[e.from].x, nodes_[e.to].x, e.z);
    double m2 = r.dot(e.information * r);
    if (e.robust)
    {
      const double m = std::sqrt(std::max(0.0, m2));
      const double k = params_.huber_k;
      m2 = m <= k ? m2 : 2.0 * k * m - k * k;
    }
    sum += m2;
  }
  return sum;
}

MapCorrectionStep MapCorrector::optimizeAndApply(FeatureMap* map)
{
  MapCorrectionStep step;
  pending_loop_ = false;
  const int n = static_cast<int>(nodes_.size());
  if (n < 2 || map == nullptr)
  {
    return step;
  }
  step.chi2_before = chi2();
  const int dim = 3 * n;
  std::vector<Eigen::Vector3d> backup(n);
  for (int i = 0; i < n; ++i)
  {
    backup[i] = nodes_[i].x;
  }
  double current = step.chi2_before;
  for (int it = 0; it < params_.iterations; ++it)
  {
    std::vector<Eigen::Triplet<double>> triplets;
    triplets.reserve(edges_.size() * 36 + 3);
    Eigen::VectorXd b = Eigen::VectorXd::Zero(dim);
    for (const Edge& e : edges_)
    {
      Eigen::Matrix3d Ja;
      Eigen::Matrix3d Jb;
      const Eigen::Vector3d r = residual(nodes_[e.from].x, nodes_[e.to].x, e.z, &Ja, &Jb);
      Eigen::Matrix3d W = e.information;
      if (e.robust)
      {
        const double m = std::sqrt(std::max(0.0, r.dot(e.information * r)));
        if (m > params_.huber_k)
        {
          W *= params_.huber_k / m;
        }
      }
      const int ia = 3 * e.from;
      const int ib = 3 * e.to;
      const Eigen::Matrix3d Haa = Ja.transpose() * W * Ja;
      const Eigen::Matrix3d Hab = Ja.transpose() * W * Jb;
      const Eigen::Matrix3d Hbb = Jb.transpose() * W * Jb;
      b.segment<3>(ia) += Ja.transpose() * W * r;
      b.segment<3>(ib) += Jb.transpose() * W * r;
      for (int r0 = 0; r0 < 3; ++r0)
      {
        for (int c0 = 0; c0 < 3; ++c0)
        {
          triplets.emplace_back(ia + r0, ia + c0, Haa(r0, c0));
          triplets.emplace_back(ib + r0, ib + c0, Hbb(r0, c0));
          triplets.emplace_back(ia + r0, ib + c0, Hab(r0, c0));
          triplets.emplace_back(ib + c0, ia + r0, Hab(r0, c0));
        }
      }
    }
    // Gauge: the first node stays where it is.
    for (int d = 0; d < 3; ++d)
    {
      triplets.emplace_back(d, d, 1e12);
    }
    Eigen::SparseMatrix<double> H(dim, dim);
    H.setFromTriplets(triplets.begin(), triplets.end());
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver;
    solver.compute(H);
    if (solver.info() != Eigen::Success)
    {
      break;
    }
    const Eigen::VectorXd dx = solver.solve(-b);
    if (solver.info() != Eigen::Success || !dx.allFinite())
    {
      break;
    }
    std::vector<Eigen::Vector3d> before(n);
    for (int i = 0; i < n; ++i)
    {
      before[i] = nodes_[i].x;
      nodes_[i].x += dx.segment<3>(3 * i);
      nodes_[i].x.z() = wrap(nodes_[i].x.z());
    }
    const double next = chi2();
    if (!(next <= current * (1.0 + 1e-9)))
    {
      for (int i = 0; i < n; ++i)
      {
        nodes_[i].x = before[i];
      }
      break;
    }
    const bool converged = current - next < 1e-6 * std::max(1.0, current);
    current = next;
    if (converged)
    {
      break;
    }
  }
  step.chi2_after = current;

  // Re-cast every node's cells with its corrected pose: the rigid motion from the pose it was mapped
  // with to the graph's.
  std::vector<int> rows;
  std::vector<Eigen::Vector2d> positions;
  for (std::size_t row = 0; row < map->size(); ++row)
  {
    const int owner = nodeAt(map->stamp(row));
    if (owner < 0)
    {
      continue;
    }
    const Node& node = nodes_[owner];
    const Eigen::Vector2d local = rot(node.mapped.z()).transpose() * (map->mappedPosition(row) - node.mapped.head<2>());
    const Eigen::Vector2d p = node.x.head<2>() + rot(node.x.z()) * local;
    step.max_cell_move_m = std::max(step.max_cell_move_m, (p - map->positions()[row]).norm());
    rows.push_back(static_cast<int>(row));
    positions.push_back(p);
  }
  if (params_.max_cell_move_m > 0.0 && step.max_cell_move_m > params_.max_cell_move_m)
  {
    // Refused: back to the poses the cells are placed with, without the loop edges since the last
    // applied optimization (the ones that asked for it).
    for (Node& node : nodes_)
    {
      node.x = node.applied;
    }
    std::vector<Edge> kept;
    kept.reserve(edges_.size());
    for (std::size_t i = 0; i < edges_.size(); ++i)
    {
      if (i < edges_applied_ || !edges_[i].loop)
      {
        kept.push_back(edges_[i]);
      }
    }
    edges_.swap(kept);
    edges_applied_ = edges_.size();
    ++refused_;
    step.refused = true;
    return step;
  }
  ++optimizations_;
  step.optimized = true;
  edges_applied_ = edges_.size();
  step.cells_moved = map->move(rows, positions);
  for (Node& node : nodes_)
  {
    node.applied = node.x;
  }
  return step;
}

}  // namespace localizer
