#pragma once
// Two global signatures of a shape beside its ISC-HKS matrix, for the
// classes whose parts say little on their own (vases, cups, tables, chairs:
// nearly rigid, with heat signatures alike from one to the next):
//
// - a Shape-DNA profile (Reuter, Wolter, Peinecke 2006): the logarithms of
//   the lowest non-zero Laplace–Beltrami eigenvalues, centred on their mean.
//   Intrinsic (a bending leaves it nearly unchanged) and, being centred
//   logarithms, free of the global scale (λ scales as 1 / area);
// - shell harmonics, after the spherical harmonic descriptor of Kazhdan,
//   Funkhouser and Rusinkiewicz (2003): the surface's area cut into
//   concentric shells about its centroid, and in each shell the energy of
//   each spherical-harmonic band of how that area is spread over the
//   directions. Extrinsic: it tells a cup from a vase and a table from a
//   chair, and moves, turns and scalings leave it as it is (a band's
//   energy does not change under rotation).
//
// Both are computed from what describe() has at hand (the spectrum of its
// operator and the resampled mesh), so they cost next to nothing. Shell
// harmonics replaced a D2 shape distribution (Osada et al. 2002) of the
// samples in 2026-12: one to two points more leave-one-out on the shared
// set and every TOSCA four-legged pose right (docs/RESULTS.md).

#include <vector>

#include "isc/core/mesh.h"

namespace isc {

/// Defaults, chosen on the shared SHREC 2007 set by leave-one-out
/// (docs/RESULTS.md); results there barely move between 20 and 40
/// eigenvalues, or between 8 and 16 shells and 6 and 16 bands.
constexpr int kShapeDnaCount = 30;
constexpr int kHarmonicShells = 8;
constexpr int kHarmonicBands = 8;  ///< degrees l = 0 … 7
/// The shells span radii [0, kHarmonicRange) in units of the surface's mean
/// distance to its centroid; area farther out counts in the last shell.
constexpr double kHarmonicRange = 2.0;

struct GlobalDescriptor {
  /// log λ_k − mean, for the `count` lowest eigenvalues above the first
  /// (the constant mode's, 0); fewer when the spectrum is shorter.
  std::vector<float> shape_dna;
  /// Shell harmonics: shells × bands values, shell-major (shell s, degree l
  /// at s · bands + l); kHarmonicShells × kHarmonicBands from describe().
  std::vector<float> harmonics;

  bool empty() const { return shape_dna.empty() && harmonics.empty(); }
  /// Both parts present (what the fused distance needs).
  bool complete() const { return !shape_dna.empty() && !harmonics.empty(); }
};

/// The Shape-DNA profile of an ascending spectrum whose first value is the
/// constant mode's: log λ_2 … log λ_{count+1}, minus their mean. Values at
/// or below 1e-12 · λ_max (a second zero eigenvalue of a mesh in pieces)
/// are skipped. Throws InvalidInput for count < 1, or fewer than two
/// usable eigenvalues.
std::vector<float> shape_dna(const Eigen::VectorXd& eigenvalues, int count = kShapeDnaCount);

/// The shell harmonics of a mesh's surface (mesh units are free: the
/// result is the same for any move, rotation or scaling of the mesh):
/// - points: in every face, the three points of barycentric coordinates
///   (4, 1, 1)/6 and its permutations, each weighing a third of the face's
///   area over the whole area (a rule exact for quadratic functions);
/// - c, their weighted mean (the surface's centroid), ρ their weighted mean
///   distance to it; a point at x has radius r = |x − c| / ρ and direction
///   u = (x − c) / |x − c|;
/// - shells: `shells` of equal width over r in [0, kHarmonicRange); a
///   point's weight is split linearly between the two shells whose middles
///   its radius lies between (all of it in the first or last shell inside
///   the first middle or beyond the last one);
/// - value of shell s and degree l (0 ≤ l < bands): √(Σ_m |Σ_p w_ps Y_lm(u_p)|²),
///   Y_lm the orthonormal spherical harmonics, w_ps point p's weight in
///   shell s. By the addition theorem the square is also
///   Σ_p Σ_q w_ps w_qs (2l + 1) / (4π) P_l(u_p · u_q).
/// Summed in face order: the same bytes on every run. Throws InvalidInput
/// for shells or bands below 1, a face indexing no vertex, or a surface of
/// no area (or whose points all coincide).
std::vector<float> shell_harmonics(const TriMesh& mesh, int shells = kHarmonicShells, int bands = kHarmonicBands);

/// Distances between two global descriptors: the Euclidean distance of the
/// Shape-DNA profiles over their common length, and the Euclidean distance
/// of the shell harmonics. Throws InvalidInput for empty parts, or shell
/// harmonics of different lengths.
double shape_dna_distance(const GlobalDescriptor& a, const GlobalDescriptor& b);
double harmonics_distance(const GlobalDescriptor& a, const GlobalDescriptor& b);

}  // namespace isc
