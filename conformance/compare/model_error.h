// Model error: how far a variant's own model (its CPU reference, in double) is from the
// ground truth (ground_truth.h), on the suite's vectors and on directional albedo; plus
// the light-unit and reciprocity findings. Needs no device.
#pragma once
#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "conformance/vectors/vectors.h"
#include "model/format.h"
#include "model/variant_key.h"

namespace brdfgen::compare {

using RGB = std::array<double, 3>;
// A variant's model: its radiance toward v for a unit light from l, for one record.
using Model = std::function<RGB(const vectors::BrdfInput&)>;

// The variant's CPU reference (ref::brdf_direct<double> over planFor(key)).
Model referenceModel(const VariantKey& key);

// Relative error of one result: max over channels |x - t| / max(max_c |t_c|, kErrorFloor).
// Below the floor (1e-4 of a unit light, 1/3000 of a white Lambert's peak) the error is
// absolute, so a variant is not charged for digits no display shows.
inline constexpr double kErrorFloor = 1e-4;
double relativeError(const RGB& x, const RGB& truth);

struct ErrorStats {
  std::string category;
  uint64_t vectors = 0;
  uint64_t measured = 0;              // variant and ground truth both finite: the statistics cover these
  uint64_t nonFinite = 0;             // the variant's model is NaN or inf in some channel
  uint64_t negative = 0;              // the variant's model is negative in some channel
  uint64_t truthSingular = 0;         // the ground truth is not finite (alpha = 0 on the mirror direction)
  double max = 0, mean = 0, p99 = 0;  // of the relative error
  double maxAbs = 0;                  // max over the measured vectors and channels of |x - t| (radiance, unit light)
};

struct ModelError {
  std::vector<ErrorStats> total;     // selection order, then "all"
  std::vector<ErrorStats> specular;  // the variant with albedo = 0 against the ground truth's specular
  const ErrorStats& totalAll() const { return total.back(); }
  const ErrorStats& specularAll() const { return specular.back(); }
  // The headline numbers: kWorkflow (the random vectors as the metalness workflow feeds the
  // BRDF) when the random category was run, else every vector. The edge categories (HDR albedo
  // up to FLT_MAX, subnormals, exact grazing) have their own rows; averaged in, they would
  // swamp it.
  const ErrorStats& totalHeadline() const { return headline(total); }
  const ErrorStats& specularHeadline() const { return headline(specular); }
  static const ErrorStats& headline(const std::vector<ErrorStats>& stats);
};

// The ground truth over a selection, computed once and shared by every variant.
// A set derived from the `random` category, reported after the categories and not counted
// in "all": the same n, v, l, roughness and albedo, as the metalness workflow feeds the BRDF:
// metalness 0 or 1 (rounded) and f0 = 0.04 for the dielectrics, f0 = albedo for the metals.
// The random category's independent f0 in [0, 1]^3 and fractional metalness make
// dielectrics with f0 = 0.9, where the (1 - F) balance of the diffuse dominates the error.
inline constexpr const char* kWorkflow = "random-workflow";

class TruthTable {
 public:
  using Progress = std::function<void(uint64_t done, uint64_t total)>;
  TruthTable(const vectors::Selection& selection, ref::Format format, const Progress& progress = {});
  // Records drawn elsewhere (recommend's scene domain), each tagged with its index into
  // vectors::categories(); the rows come in `categories` order. No kWorkflow copy: the
  // headline is then "all".
  TruthTable(std::vector<vectors::BrdfInput> records, std::vector<uint8_t> category, std::vector<size_t> categories,
             ref::Format format);
  const vectors::Selection& selection() const { return selection_; }
  size_t size() const { return records_.size(); }

 private:
  friend ModelError measureModelError(const Model&, const TruthTable&);
  void evaluate(ref::Format format, const Progress& progress);  // rounds the records, then the truth of each
  vectors::Selection selection_;
  std::vector<vectors::BrdfInput> records_;  // rounded to the format, as the device sees them
  std::vector<uint8_t> category_;
  std::vector<RGB> specular_, total_;
};

ModelError measureModelError(const Model& model, const TruthTable& truth);

// ---- Findings ----------------------------------------------------------------------------

struct Findings {
  // The variant's diffuse lobe (its response to albedo) over Lambert's albedo/pi, at
  // v = l = n, f0 = 0, metalness 0, roughness 0.5: 1 radiometric, pi when 1/pi is missing.
  double diffuseScale = 0;
  // The variant's specular over the ground truth's at v = l = n, roughness 1, f0 = 1, metalness 1.
  double specularScale = 0;
  // f(v, l) / f(l, v) at n.v = 0.25, n.l = 0.9 (f = radiance / n.l); 1 for any BRDF.
  double specularReciprocity = 0, diffuseReciprocity = 0;
  std::string units;               // one line: the light-unit convention
  std::vector<std::string> notes;  // findings, one sentence each
};
// `key` (optional) names the axis values behind a finding.
Findings findingsOf(const Model& model, const VariantKey* key = nullptr);

// ---- Directional albedo ------------------------------------------------------------------

// E(v) = integral over the hemisphere of f_r (n.l) d(omega_l), by quadrature (64 x 64 nodes
// following the ground truth's lobe: Gauss-Legendre up to the horizon, midpoint in phi) on a
// grid of roughness {0.1, 0.25, 0.5, 0.75, 1} x cos(theta_v) {0.1 .. 1}. Two setups:
//   furnace:    f0 = 1, metalness = 1, albedo = 0 (F = 1: specular energy of single scattering)
//   dielectric: f0 = 0.04, metalness = 0, albedo = 1 (specular + diffuse)
struct AlbedoPoint {
  double roughness = 0, cosTheta_v = 0, variant = 0, truth = 0;
};
struct AlbedoError {
  std::string setup;
  std::vector<AlbedoPoint> points;
  double maxAbs = 0, meanAbs = 0, maxRel = 0;  // |E_variant - E_truth|, and over E_truth
  uint64_t nonFinite = 0;                      // grid points where the variant's E is not finite
};

// The quadrature nodes and the ground truth's E, computed once.
class AlbedoTable {
 public:
  AlbedoTable();
  static const std::vector<double>& roughnessGrid();
  static const std::vector<double>& cosThetaGrid();

 private:
  friend std::vector<AlbedoError> measureAlbedo(const Model&, const AlbedoTable&);
  struct Node {
    vectors::BrdfInput record;  // the setup's inputs with this node's l
    double weight;              // quadrature weight (solid angle / pdf / count)
  };
  struct Point {
    double roughness, cosTheta_v;
    std::vector<Node> specular, diffuse;  // over the half vector; over l (cosine-weighted)
  };
  struct Setup {
    std::string name;
    std::vector<Point> points;
    std::vector<double> truth;  // E of the ground truth per point
    bool diffuse;               // albedo > 0: the diffuse lobe counts
  };
  std::vector<Setup> setups_;
};

std::vector<AlbedoError> measureAlbedo(const Model& model, const AlbedoTable& table);

}  // namespace brdfgen::compare
