#include "isc/descriptor/chart.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <queue>

#include "isc/core/exceptions.h"

namespace isc {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct HeapEntry {
  double distance;
  int vertex;
  bool operator>(const HeapEntry& o) const {
    return distance > o.distance || (distance == o.distance && vertex > o.vertex);
  }
};
using MinHeap = std::priority_queue<HeapEntry, std::vector<HeapEntry>, std::greater<HeapEntry>>;

}  // namespace

PolarChartBuilder::PolarChartBuilder(const TriMesh& mesh) : V_(mesh.V) {
  require_pipeline_mesh(mesh, "polar chart");
  const auto n = static_cast<int>(mesh.V.rows());
  std::vector<std::vector<int>> adjacent(n);
  normals_ = Eigen::Matrix<double, Eigen::Dynamic, 3>::Zero(n, 3);
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
    const Eigen::Vector3d p = mesh.V.row(mesh.F(f, 0)), q = mesh.V.row(mesh.F(f, 1)), r = mesh.V.row(mesh.F(f, 2));
    const Eigen::RowVector3d area_normal = 0.5 * (q - p).cross(r - p).transpose();  // |.| = area
    for (int c = 0; c < 3; ++c) {
      const int a = mesh.F(f, c), b = mesh.F(f, (c + 1) % 3);
      adjacent[a].push_back(b);
      adjacent[b].push_back(a);
      normals_.row(a) += area_normal;
    }
  }
  offsets_.assign(n + 1, 0);
  for (int v = 0; v < n; ++v) {
    auto& list = adjacent[v];
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
    offsets_[v + 1] = offsets_[v] + static_cast<int>(list.size());
  }
  neighbours_.reserve(offsets_.back());
  for (int v = 0; v < n; ++v)
    for (int u : adjacent[v]) neighbours_.push_back(u);

  F_ = mesh.F;
  face_lengths_.resize(F_.rows(), 3);
  for (Eigen::Index f = 0; f < F_.rows(); ++f)
    for (int c = 0; c < 3; ++c)
      face_lengths_(f, c) = (mesh.V.row(F_(f, (c + 1) % 3)) - mesh.V.row(F_(f, (c + 2) % 3))).norm();
  face_offsets_.assign(n + 1, 0);
  for (Eigen::Index f = 0; f < F_.rows(); ++f)
    for (int c = 0; c < 3; ++c) ++face_offsets_[F_(f, c) + 1];
  for (int v = 0; v < n; ++v) face_offsets_[v + 1] += face_offsets_[v];
  incident_faces_.resize(face_offsets_.back());
  std::vector<int> fill(face_offsets_.begin(), face_offsets_.end() - 1);
  for (Eigen::Index f = 0; f < F_.rows(); ++f)
    for (int c = 0; c < 3; ++c) incident_faces_[fill[F_(f, c)]++] = static_cast<int>(f);
}

namespace {

/// Distance at c from a planar wavefront through a (value ta) and b (tb),
/// with the triangle laid out from its edge lengths; +inf when the front
/// does not reach c through the edge ab (then edge updates apply).
double triangle_update(double ta, double tb, double ab, double ac, double bc) {
  // a at (0, 0), b at (ab, 0), c above the x axis; the virtual source s of
  // the front lies below it, |s − a| = ta and |s − b| = tb.
  const double cx = (ab * ab + ac * ac - bc * bc) / (2.0 * ab);
  const double cy = std::sqrt(std::max(0.0, ac * ac - cx * cx));
  const double sx = (ta * ta - tb * tb + ab * ab) / (2.0 * ab);
  const double sy2 = ta * ta - sx * sx;
  if (sy2 < 0.0 || cy <= 0.0) return kInf;
  const double sy = -std::sqrt(sy2);
  // The straight ray s → c must cross the segment ab (causality).
  const double x = sx + (cx - sx) * (-sy) / (cy - sy);
  if (x < 0.0 || x > ab) return kInf;
  return std::hypot(cx - sx, cy - sy);
}

}  // namespace

void PolarChartBuilder::march(const std::vector<char>& allowed, const std::vector<int>& sources,
                              const std::vector<int>& needed, std::vector<double>& dist,
                              std::vector<int>& label) const {
  std::fill(dist.begin(), dist.end(), kInf);
  std::fill(label.begin(), label.end(), -1);
  std::vector<char> frozen(dist.size(), 0), wanted(dist.size(), 0);
  std::size_t remaining = 0;
  for (int v : needed)
    if (!wanted[v]) {
      wanted[v] = 1;
      ++remaining;
    }
  MinHeap heap;
  for (std::size_t s = 0; s < sources.size(); ++s) {
    const int v = sources[s];
    if (label[v] >= 0) continue;  // a repeated landmark
    dist[v] = 0.0;
    label[v] = static_cast<int>(s);
    heap.push({0.0, v});
  }
  auto offer = [&](int c, double t, int from) {
    if (t < dist[c]) {
      dist[c] = t;
      label[c] = label[from];
      heap.push({t, c});
    }
  };
  while (!heap.empty()) {
    const HeapEntry top = heap.top();
    heap.pop();
    const int v = top.vertex;
    if (frozen[v] || top.distance > dist[v]) continue;
    frozen[v] = 1;
    // A frozen vertex is never offered again: once the needed ones are all
    // frozen, the rest of the march cannot change them.
    if (wanted[v] && --remaining == 0) break;
    for (int k = face_offsets_[v]; k < face_offsets_[v + 1]; ++k) {
      const int f = incident_faces_[k];
      const int cv = F_(f, 0) == v ? 0 : F_(f, 1) == v ? 1 : 2;
      for (int ct = 0; ct < 3; ++ct) {
        const int target = F_(f, ct);
        if (ct == cv || frozen[target] || !allowed[target]) continue;
        const int co = 3 - cv - ct;
        const int other = F_(f, co);
        // Edge lengths by the corner they face.
        const double l_vt = face_lengths_(f, co), l_ot = face_lengths_(f, cv), l_vo = face_lengths_(f, ct);
        double t = dist[v] + l_vt;
        int from = v;
        // (The edge update from `other` was offered when it froze.)
        if (frozen[other]) {
          const double tri = triangle_update(dist[v], dist[other], l_vo, l_vt, l_ot);
          if (tri < t) {
            t = tri;
            from = dist[v] <= dist[other] ? v : other;
          }
        }
        offer(target, t, from);
      }
    }
  }
}

namespace {

/// Throws InvalidInput unless the arguments of PolarChartBuilder::chart fit
/// a mesh of n vertices (see chart.h).
void check_chart_arguments(int n, int center, const Eigen::VectorXd& distance, const Eigen::VectorXd& key,
                           const std::vector<double>& radii, int angular_bins) {
  if (center < 0 || center >= n) throw InvalidInput("polar chart: centre " + std::to_string(center) + " out of range");
  if (distance.size() != n || key.size() != n)
    throw InvalidInput("polar chart: distance and key fields must have one value per vertex");
  if (radii.empty() || angular_bins < 1) throw InvalidInput("polar chart: needs at least one ring and one angular bin");
  for (std::size_t i = 0; i < radii.size(); ++i)
    if (!(radii[i] > 0.0) || !std::isfinite(radii[i]) || (i > 0 && !(radii[i] > radii[i - 1])))
      throw InvalidInput("polar chart: radii must be positive and increasing");
}

/// Step 1, the chart: in_chart[v] for d ≤ r_max, and for the centre. Throws
/// InvalidInput if no vertex lies beyond r_max.
std::vector<char> chart_vertices(const Eigen::VectorXd& distance, double r_max, int center) {
  const auto n = static_cast<int>(distance.size());
  std::vector<char> in_chart(n);
  bool outside = false;
  for (int v = 0; v < n; ++v) {
    in_chart[v] = distance[v] <= r_max;
    outside |= !in_chart[v];
  }
  if (!outside) {
    throw InvalidInput("polar chart: radius " + std::to_string(r_max) + " covers the whole shape around vertex " +
                       std::to_string(center) + " (radii larger than the shape)");
  }
  in_chart[center] = 1;
  return in_chart;
}

/// Step 1, the borders: border i holds the chart vertices within r_i that
/// touch (CSR adjacency) a vertex beyond r_i, in vertex order. An empty
/// outermost border gets the centre.
std::vector<std::vector<int>> ring_borders(const std::vector<char>& in_chart, const Eigen::VectorXd& distance,
                                           const std::vector<double>& radii, const std::vector<int>& offsets,
                                           const std::vector<int>& neighbours, int center) {
  const auto n = static_cast<int>(in_chart.size());
  const auto R = static_cast<int>(radii.size());
  std::vector<std::vector<int>> border(R);
  for (int v = 0; v < n; ++v) {
    if (!in_chart[v]) continue;
    for (int i = 0; i < R; ++i) {
      const double r = radii[i];
      if (distance[v] > r) continue;
      for (int k = offsets[v]; k < offsets[v + 1]; ++k)
        if (distance[neighbours[k]] > r) {
          border[i].push_back(v);
          break;
        }
    }
  }
  auto& outer = border.back();
  if (outer.empty()) outer.push_back(center);
  return border;
}

/// The outermost ring's landmarks in the order chosen, each with its
/// in-chart distance field (exact on the borders).
struct OuterLandmarks {
  std::vector<int> chosen;
  std::vector<std::vector<double>> field;
};

/// Step 2: A landmarks on the outermost border, N (largest key) first, then
/// farthest-first. march(sources, needed, dist, label) marches inside the chart.
template <class March>
OuterLandmarks outer_landmarks(const std::vector<std::vector<int>>& border, const Eigen::VectorXd& distance,
                               const Eigen::VectorXd& key, int A, const March& march) {
  const auto n = static_cast<int>(distance.size());
  const auto& outer = border.back();
  // The landmark fields are read on the borders only.
  std::vector<int> on_borders;
  for (const auto& b : border) on_borders.insert(on_borders.end(), b.begin(), b.end());

  OuterLandmarks result;
  std::vector<double> nearest(n, kInf), dist(n);
  std::vector<int> label(n);
  auto better = [&](int a, int b, double score_a, double score_b) {  // is a a better pick than b?
    if (score_a != score_b) return score_a > score_b;
    if (key[a] != key[b]) return key[a] > key[b];
    if (distance[a] != distance[b]) return distance[a] < distance[b];
    return a < b;
  };
  for (int a = 0; a < A; ++a) {
    int pick = -1;
    double pick_score = -kInf;
    for (int v : outer) {
      // N maximizes the key alone; later landmarks the distance to the chosen
      // ones (an unreachable border vertex is never picked over a reachable one).
      const double score = a == 0 ? 0.0 : (std::isfinite(nearest[v]) ? nearest[v] : -1.0);
      if (pick < 0 || better(v, pick, score, pick_score)) {
        pick = v;
        pick_score = score;
      }
    }
    result.chosen.push_back(pick);
    march({pick}, on_borders, dist, label);
    for (int v = 0; v < n; ++v) nearest[v] = std::min(nearest[v], dist[v]);
    result.field.push_back(dist);
  }
  return result;
}

/// Step 3: the order of the chosen landmarks by angle around the centre c in
/// its tangent plane (normal: `normal`, unnormalized), starting at chosen[0].
std::vector<int> cyclic_order(const std::vector<int>& chosen, const Vertices& V, int center, Eigen::Vector3d normal) {
  const auto A = static_cast<int>(chosen.size());
  std::vector<int> order(A);
  std::iota(order.begin(), order.end(), 0);
  if (A > 1) {
    if (normal.norm() > 0.0) normal.normalize();
    const Eigen::Vector3d c = V.row(center).transpose();
    auto project = [&](int v) {
      const Eigen::Vector3d q = V.row(v).transpose() - c;
      return Eigen::Vector3d(q - q.dot(normal) * normal);
    };
    Eigen::Vector3d e1 = project(chosen[0]);
    if (e1.norm() == 0.0) e1 = normal.unitOrthogonal();
    e1.normalize();
    const Eigen::Vector3d e2 = normal.cross(e1);
    std::vector<double> angle(A, 0.0);
    for (int a = 1; a < A; ++a) {
      const Eigen::Vector3d q = project(chosen[a]);
      double t = std::atan2(q.dot(e2), q.dot(e1));
      if (t < 0.0) t += 2.0 * M_PI;
      angle[a] = t;
    }
    std::stable_sort(order.begin() + 1, order.end(), [&](int x, int y) { return angle[x] < angle[y]; });
  }
  return order;
}

/// Step 4: all R·A landmarks, index ring·A + a: the outer ring's in cyclic
/// order, and on each inner border the vertex nearest to the outer landmark a
/// (ties to the lower index; the centre if the border is empty).
std::vector<int> all_landmarks(const OuterLandmarks& outer, const std::vector<int>& order,
                               const std::vector<std::vector<int>>& border, int center) {
  const auto R = static_cast<int>(border.size());
  const auto A = static_cast<int>(order.size());
  std::vector<int> landmarks(R * A, center);
  for (int a = 0; a < A; ++a) {
    const int slot = order[a];
    landmarks[((R - 1) * A + a)] = outer.chosen[slot];
    const auto& from_outer = outer.field[slot];
    for (int i = 0; i < R - 1; ++i) {
      const auto& b = border[i];
      int best = center;
      for (int v : b)
        if (best == center || from_outer[v] < from_outer[best] || (from_outer[v] == from_outer[best] && v < best))
          best = v;
      landmarks[(i * A + a)] = best;
    }
  }
  return landmarks;
}

/// Step 5: the bin ring·A + a of each chart vertex, a its nearest landmark of
/// its ring (−1 outside the chart or unreached). march as for outer_landmarks.
template <class March>
std::vector<int> assign_bins(const std::vector<char>& in_chart, const Eigen::VectorXd& distance,
                             const std::vector<double>& radii, const std::vector<int>& landmarks, int A,
                             const March& march) {
  const auto n = static_cast<int>(in_chart.size());
  const auto R = static_cast<int>(radii.size());
  auto ring_of = [&](double d) {
    int i = 0;
    while (i < R - 1 && d > radii[i]) ++i;
    return i;
  };
  std::vector<int> bin(n, -1);
  std::vector<std::vector<int>> ring(R);
  for (int v = 0; v < n; ++v)
    if (in_chart[v]) ring[ring_of(distance[v])].push_back(v);
  std::vector<double> dist(n);
  std::vector<int> label(n);
  for (int i = 0; i < R; ++i) {
    const std::vector<int> sources(landmarks.begin() + i * A, landmarks.begin() + (i + 1) * A);
    march(sources, ring[i], dist, label);
    for (int v : ring[i])
      if (label[v] >= 0) bin[v] = i * A + label[v];
  }
  return bin;
}

}  // namespace

PolarChart PolarChartBuilder::chart(int center, const Eigen::VectorXd& distance, const Eigen::VectorXd& key,
                                    const std::vector<double>& radii, int angular_bins) const {
  const auto n = static_cast<int>(V_.rows());
  check_chart_arguments(n, center, distance, key, radii, angular_bins);
  const std::vector<char> in_chart = chart_vertices(distance, radii.back(), center);
  const std::vector<std::vector<int>> border = ring_borders(in_chart, distance, radii, offsets_, neighbours_, center);
  auto march_in_chart = [&](const std::vector<int>& sources, const std::vector<int>& needed, std::vector<double>& dist,
                            std::vector<int>& label) { march(in_chart, sources, needed, dist, label); };
  const OuterLandmarks outer = outer_landmarks(border, distance, key, angular_bins, march_in_chart);
  const std::vector<int> order = cyclic_order(outer.chosen, V_, center, normals_.row(center).transpose());

  PolarChart chart;
  chart.center = center;
  chart.rings = static_cast<int>(radii.size());
  chart.angular_bins = angular_bins;
  chart.landmarks = all_landmarks(outer, order, border, center);
  chart.bin = assign_bins(in_chart, distance, radii, chart.landmarks, angular_bins, march_in_chart);
  return chart;
}

Eigen::MatrixXd PolarChart::bin_means(const Eigen::MatrixXd& fields) const {
  if (fields.rows() != static_cast<Eigen::Index>(bin.size()))
    throw InvalidInput("polar chart: field has " + std::to_string(fields.rows()) + " rows for " +
                       std::to_string(bin.size()) + " vertices");
  const int bins = rings * angular_bins;
  Eigen::MatrixXd sum = Eigen::MatrixXd::Zero(bins, fields.cols());
  std::vector<int> count(bins, 0);
  for (std::size_t v = 0; v < bin.size(); ++v) {
    if (bin[v] < 0) continue;
    sum.row(bin[v]) += fields.row(static_cast<Eigen::Index>(v));
    ++count[bin[v]];
  }
  for (int b = 0; b < bins; ++b) {
    if (count[b] > 0)
      sum.row(b) /= count[b];
    else
      sum.row(b) = fields.row(landmarks[b]);
  }
  return sum;
}

}  // namespace isc
