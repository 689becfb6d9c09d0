#include "isc/descriptor/chart.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "isc/core/exceptions.h"

namespace isc {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// The march's queue: the vertices not yet frozen that a front reached,
/// each once, the least (dist[v], v) first, with a decrease when a vertex's
/// distance falls. The order is that total order alone, so it is the order
/// of any queue of those keys. A 4-ary heap holding its keys beside the
/// vertices: half the levels of a binary one, and each level's children in
/// one cache line.
class VertexQueue {
 public:
  explicit VertexQueue(std::size_t n) : where_(n, -1) {}
  bool empty() const { return heap_.empty(); }
  /// v's distance has just been set lower (or first set) to d: queue it, or
  /// move it up.
  void lowered(int v, double d) {
    if (where_[v] < 0) {
      where_[v] = static_cast<int>(heap_.size());
      heap_.push_back({d, v});
    }
    up(where_[v], {d, v});
  }
  /// Empties the queue (what an early stop leaves in it).
  void clear() {
    for (const Entry& e : heap_) where_[e.v] = -1;
    heap_.clear();
  }
  int pop() {
    const int top = heap_.front().v;
    where_[top] = -1;
    const Entry last = heap_.back();
    heap_.pop_back();
    if (!heap_.empty()) down(0, last);
    return top;
  }

 private:
  struct Entry {
    double d;
    int v;
  };
  static bool before(const Entry& a, const Entry& b) { return a.d < b.d || (a.d == b.d && a.v < b.v); }
  void place(int slot, const Entry& e) {
    heap_[static_cast<std::size_t>(slot)] = e;
    where_[e.v] = slot;
  }
  void up(int slot, const Entry& e) {
    while (slot > 0) {
      const int parent = (slot - 1) / 4;
      if (!before(e, heap_[static_cast<std::size_t>(parent)])) break;
      place(slot, heap_[static_cast<std::size_t>(parent)]);
      slot = parent;
    }
    place(slot, e);
  }
  void down(int slot, const Entry& e) {
    const auto size = static_cast<int>(heap_.size());
    while (true) {
      const int first = 4 * slot + 1;
      if (first >= size) break;
      int child = first;
      const int stop = std::min(first + 4, size);
      for (int c = first + 1; c < stop; ++c)
        if (before(heap_[static_cast<std::size_t>(c)], heap_[static_cast<std::size_t>(child)])) child = c;
      if (!before(heap_[static_cast<std::size_t>(child)], e)) break;
      place(slot, heap_[static_cast<std::size_t>(child)]);
      slot = child;
    }
    place(slot, e);
  }
  std::vector<Entry> heap_;
  std::vector<int> where_;  // v's slot in heap_, −1 when not queued
};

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

  // The faces around each vertex, in face order, laid out for the march.
  around_offsets_.assign(n + 1, 0);
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f)
    for (int c = 0; c < 3; ++c) ++around_offsets_[mesh.F(f, c) + 1];
  for (int v = 0; v < n; ++v) around_offsets_[v + 1] += around_offsets_[v];
  around_.resize(around_offsets_.back());
  std::vector<int> fill(around_offsets_.begin(), around_offsets_.end() - 1);
  const auto length = [&](int a, int b) { return (mesh.V.row(a) - mesh.V.row(b)).norm(); };
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f)
    for (int cv = 0; cv < 3; ++cv) {
      const int v = mesh.F(f, cv);
      FaceAround& around = around_[fill[v]++];
      int i = 0;
      for (int ct = 0; ct < 3; ++ct)
        if (ct != cv) around.target[i++] = mesh.F(f, ct);
      // (|a − b| and |b − a| are the same bits: the squares do not see the sign.)
      for (int k = 0; k < 2; ++k) around.to_target[k] = length(v, around.target[k]);
      around.between = length(around.target[0], around.target[1]);
      for (int k = 0; k < 2; ++k) {
        // Target k seen from the edge v–other, other = target[1 − k].
        const double ab = around.to_target[1 - k], ac = around.to_target[k], bc = around.between;
        around.x[k] = (ab * ab + ac * ac - bc * bc) / (2.0 * ab);
        around.y[k] = std::sqrt(std::max(0.0, ac * ac - around.x[k] * around.x[k]));
      }
    }
}

namespace {

/// Distance at c from a planar wavefront through a (value ta) and b (tb),
/// with the triangle laid out from its edge lengths: a at (0, 0), b at
/// (ab, 0), c at (cx, cy) above the x axis (cx = (ab² + ac² − bc²) / 2ab,
/// cy = √(ac² − cx²)); +inf when the front does not reach c through the
/// edge ab (then edge updates apply), and +inf when it would be `bound` or
/// more: the caller keeps only a distance below `bound`.
double triangle_update(double ta, double tb, double ab, double cx, double cy, double bound) {
  // The virtual source s of the front lies below the x axis, |s − a| = ta
  // and |s − b| = tb.
  const double sx = (ta * ta - tb * tb + ab * ab) / (2.0 * ab);
  const double sy2 = ta * ta - sx * sx;
  if (sy2 < 0.0 || cy <= 0.0) return kInf;
  const double sy = -std::sqrt(sy2);
  const double dx = cx - sx, dy = cy - sy;
  // hypot(dx, dy) is within an ulp or two of √(dx² + dy²): past bound by a
  // relative 1e-12, it cannot fall below bound, and the exact value (with
  // the division below) is not needed. (Unless bound² underflows.)
  const double bound2 = bound * bound;
  if (bound2 >= std::numeric_limits<double>::min() && dx * dx + dy * dy >= bound2 * (1.0 + 1e-12)) return kInf;
  // The straight ray s → c must cross the segment ab (causality).
  const double x = sx + dx * (-sy) / dy;
  if (x < 0.0 || x > ab) return kInf;
  return std::hypot(dx, dy);
}

}  // namespace

struct PolarChartBuilder::MarchState {
  /// in_chart: 1 for the chart's vertices, 0 for the others.
  explicit MarchState(const std::vector<char>& in_chart)
      : dist(in_chart.size(), kInf),
        label(in_chart.size(), -1),
        state(in_chart),
        allowed(in_chart),
        wanted(in_chart.size(), 0),
        queue(in_chart.size()) {}
  /// Back to before any march: every vertex the last one reached unset
  /// again, and unfrozen.
  void reset() {
    for (int v : reached) {
      dist[v] = kInf;
      label[v] = -1;
      state[v] = allowed[v];
    }
    reached.clear();
    queue.clear();
  }
  std::vector<double> dist;
  std::vector<int> label;
  std::vector<char> state;    // per vertex: 0 outside the chart, 1 reachable, 2 frozen
  std::vector<char> allowed;  // the state before any march
  std::vector<char> wanted;   // the `needed` of the march under way
  std::vector<int> reached;   // the vertices the last march gave a distance
  VertexQueue queue;
};

void PolarChartBuilder::march(MarchState& m, const std::vector<int>& sources, const std::vector<int>& needed) const {
  m.reset();
  std::size_t remaining = 0;
  for (int v : needed)
    if (!m.wanted[v]) {
      m.wanted[v] = 1;
      ++remaining;
    }
  // Plain pointers: stores through the char arrays could alias a vector's
  // own pointers, which would then be read again at every step.
  double* const d = m.dist.data();
  int* const lab = m.label.data();
  char* const st = m.state.data();
  const char* const want = m.wanted.data();
  const int* const offsets = around_offsets_.data();
  const FaceAround* const around = around_.data();
  std::vector<int>& reached = m.reached;
  VertexQueue& queue = m.queue;
  constexpr char kFrozen = 2;
  for (std::size_t s = 0; s < sources.size(); ++s) {
    const int v = sources[s];
    if (lab[v] >= 0) continue;  // a repeated landmark
    d[v] = 0.0;
    lab[v] = static_cast<int>(s);
    reached.push_back(v);
    queue.lowered(v, 0.0);
  }
  while (!queue.empty()) {
    const int v = queue.pop();
    st[v] = kFrozen;
    // A frozen vertex is never offered again: once the needed ones are all
    // frozen, the rest of the march cannot change them.
    if (want[v] && --remaining == 0) break;
    const double dv = d[v];
    for (int k = offsets[v]; k < offsets[v + 1]; ++k) {
      const FaceAround& face = around[k];
      for (int i = 0; i < 2; ++i) {
        const int target = face.target[i];
        if (st[target] != 1) continue;  // frozen, or outside
        const int other = face.target[1 - i];
        double t = dv + face.to_target[i];
        int from = v;
        // (The edge update from `other` was offered when it froze.)
        if (st[other] == kFrozen) {
          // Below neither t nor d[target], a triangle update changes nothing.
          const double tri =
              triangle_update(dv, d[other], face.to_target[1 - i], face.x[i], face.y[i], std::min(t, d[target]));
          if (tri < t) {
            t = tri;
            from = dv <= d[other] ? v : other;
          }
        }
        if (t < d[target]) {
          if (d[target] == kInf) reached.push_back(target);
          d[target] = t;
          lab[target] = lab[from];
          queue.lowered(target, t);
        }
      }
    }
  }
  for (int v : needed) m.wanted[v] = 0;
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

/// Step 1, the chart: in_chart[v] for d ≤ r_max, and for the centre; and
/// its vertices in increasing order. Throws InvalidInput if no vertex lies
/// beyond r_max.
struct ChartVertices {
  std::vector<char> in_chart;
  std::vector<int> members;
};
ChartVertices chart_vertices(const Eigen::VectorXd& distance, double r_max, int center) {
  const auto n = static_cast<int>(distance.size());
  ChartVertices c;
  c.in_chart.resize(static_cast<std::size_t>(n));
  bool outside = false;
  for (int v = 0; v < n; ++v) {
    c.in_chart[v] = distance[v] <= r_max || v == center;
    outside |= !(distance[v] <= r_max);
    if (c.in_chart[v]) c.members.push_back(v);
  }
  if (!outside) {
    throw InvalidInput("polar chart: radius " + std::to_string(r_max) + " covers the whole shape around vertex " +
                       std::to_string(center) + " (radii larger than the shape)");
  }
  return c;
}

/// Step 1, the borders: border i holds the chart vertices within r_i that
/// touch (CSR adjacency) a vertex beyond r_i, in vertex order. An empty
/// outermost border gets the centre.
std::vector<std::vector<int>> ring_borders(const std::vector<int>& members, const Eigen::VectorXd& distance,
                                           const std::vector<double>& radii, const std::vector<int>& offsets,
                                           const std::vector<int>& neighbours, int center) {
  const auto R = static_cast<int>(radii.size());
  std::vector<std::vector<int>> border(R);
  for (int v : members) {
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
/// in-chart distance field on the inner borders (exact there), the one
/// place it is read: field[a][i][k] at border[i][k].
struct OuterLandmarks {
  std::vector<int> chosen;
  std::vector<std::vector<std::vector<double>>> field;
};

/// Step 2: A landmarks on the outermost border, N (largest key) first, then
/// farthest-first. march(sources, needed) marches inside the chart, leaving
/// its distances in dist.
template <class March>
OuterLandmarks outer_landmarks(const std::vector<std::vector<int>>& border, const Eigen::VectorXd& distance,
                               const Eigen::VectorXd& key, int A, const std::vector<double>& dist, const March& march) {
  const auto& outer = border.back();
  // The landmark fields are read on the borders only: the outer one for the
  // next pick, the inner ones for the inner rings' landmarks (step 4). The
  // last landmark's is read on the inner borders alone.
  std::vector<int> inner_borders, on_borders;
  for (std::size_t i = 0; i + 1 < border.size(); ++i)
    inner_borders.insert(inner_borders.end(), border[i].begin(), border[i].end());
  on_borders = inner_borders;
  on_borders.insert(on_borders.end(), outer.begin(), outer.end());

  OuterLandmarks result;
  std::vector<double> nearest(outer.size(), kInf);                   // at outer[k]
  auto better = [&](int a, int b, double score_a, double score_b) {  // is a a better pick than b?
    if (score_a != score_b) return score_a > score_b;
    if (key[a] != key[b]) return key[a] > key[b];
    if (distance[a] != distance[b]) return distance[a] < distance[b];
    return a < b;
  };
  for (int a = 0; a < A; ++a) {
    int pick = -1;
    double pick_score = -kInf;
    for (std::size_t k = 0; k < outer.size(); ++k) {
      const int v = outer[k];
      // N maximizes the key alone; later landmarks the distance to the chosen
      // ones (an unreachable border vertex is never picked over a reachable one).
      const double score = a == 0 ? 0.0 : (std::isfinite(nearest[k]) ? nearest[k] : -1.0);
      if (pick < 0 || better(v, pick, score, pick_score)) {
        pick = v;
        pick_score = score;
      }
    }
    result.chosen.push_back(pick);
    if (a + 1 < A) {
      march({pick}, on_borders);
      for (std::size_t k = 0; k < outer.size(); ++k) nearest[k] = std::min(nearest[k], dist[outer[k]]);
    } else if (!inner_borders.empty()) {
      march({pick}, inner_borders);
    }
    std::vector<std::vector<double>> field(border.size() - 1);  // none for one ring
    for (std::size_t i = 0; i + 1 < border.size(); ++i)
      for (int v : border[i]) field[i].push_back(dist[v]);
    result.field.push_back(std::move(field));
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
    for (int i = 0; i < R - 1; ++i) {
      const auto& b = border[i];
      const std::vector<double>& from_outer = outer.field[slot][i];  // at b[k]
      int best = center;
      double best_value = 0.0;
      for (std::size_t k = 0; k < b.size(); ++k) {
        const int v = b[k];
        const double value = from_outer[k];
        if (best == center || value < best_value || (value == best_value && v < best)) {
          best = v;
          best_value = value;
        }
      }
      landmarks[(i * A + a)] = best;
    }
  }
  return landmarks;
}

/// Step 5: the bin ring·A + a of each chart vertex, a its nearest landmark of
/// its ring (−1 outside the chart or unreached). march as for outer_landmarks,
/// leaving its labels in label.
template <class March>
std::vector<int> assign_bins(const std::vector<int>& members, const Eigen::VectorXd& distance,
                             const std::vector<double>& radii, const std::vector<int>& landmarks, int A,
                             const std::vector<int>& label, const March& march) {
  const auto n = static_cast<int>(distance.size());
  const auto R = static_cast<int>(radii.size());
  auto ring_of = [&](double d) {
    int i = 0;
    while (i < R - 1 && d > radii[i]) ++i;
    return i;
  };
  std::vector<int> bin(n, -1);
  std::vector<std::vector<int>> ring(R);
  for (int v : members) ring[ring_of(distance[v])].push_back(v);
  for (int i = 0; i < R; ++i) {
    const std::vector<int> sources(landmarks.begin() + i * A, landmarks.begin() + (i + 1) * A);
    march(sources, ring[i]);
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
  const ChartVertices vertices = chart_vertices(distance, radii.back(), center);
  const std::vector<std::vector<int>> border =
      ring_borders(vertices.members, distance, radii, offsets_, neighbours_, center);
  MarchState state(vertices.in_chart);
  auto march_in_chart = [&](const std::vector<int>& sources, const std::vector<int>& needed) {
    march(state, sources, needed);
  };
  const OuterLandmarks outer = outer_landmarks(border, distance, key, angular_bins, state.dist, march_in_chart);
  const std::vector<int> order = cyclic_order(outer.chosen, V_, center, normals_.row(center).transpose());

  PolarChart chart;
  chart.center = center;
  chart.rings = static_cast<int>(radii.size());
  chart.angular_bins = angular_bins;
  chart.landmarks = all_landmarks(outer, order, border, center);
  chart.bin =
      assign_bins(vertices.members, distance, radii, chart.landmarks, angular_bins, state.label, march_in_chart);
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
