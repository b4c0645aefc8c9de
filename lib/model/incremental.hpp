// The incremental model of section 5, Eq. (delevolutionprop), with the moduli
// of Eqs. (B)-(G) evaluated at the momentary state, integrated along a strain
// path. docs/model.md explains the reading of the sign and reference terms.
#pragma once

#include <Eigen/Dense>
#include <string>
#include <vector>

#include "core/series.hpp"
#include "model/calibration.hpp"
#include "model/relations.hpp"

namespace anisogran::model {

struct IncrementalParameters {
  CompressionRelations compression;  // F_v(nu) and d ln F_v / d(-eps_v)
  BulkParameters bulk;
  double a_I = 0;
  double a_II = 0;
  ShearModulusParameters shear_modulus;
  ShearEvolution evolution;  // s_dev^max, F_dev^max, beta_F at the path's nu
};

// Collects what the incremental model needs from fitted parameters at one
// volume fraction; Error naming each missing group.
IncrementalParameters incremental_parameters(const ModelParameters& model, double volume_fraction);

struct ModelState {
  double scaled_pressure = 0;           // P*
  double scaled_deviatoric_stress = 0;  // sigma*_dev
  double deviatoric_fabric = 0;         // F_dev
  double isotropic_fabric = 0;          // F_v
  double volume_fraction = 0;           // nu
};

struct Moduli {
  double bulk = 0;               // B, Eq. (B)
  double first_anisotropy = 0;   // A_1, Eq. (A_1)
  double second_anisotropy = 0;  // A_2, Eq. (A_2)
  double octahedral_shear = 0;   // Goct, Eq. (G)
};
Moduli moduli_at(const IncrementalParameters& p, const ModelState& state);

// A leg of the path: a total deviatoric strain eps_dev or volumetric strain
// 3 eps_v (compression positive), applied with the other held at zero.
struct PathSegment {
  enum class Kind { deviatoric, volumetric } kind = Kind::deviatoric;
  double strain = 0;
};
// "dev:+0.4,dev:-0.8,vol:0.01": comma-separated kind:signed-amount; Error
// naming the offending piece otherwise.
std::vector<PathSegment> parse_path(const std::string& text);

struct IntegrationOptions {
  double steps_per_unit_strain = 1000;  // output points (and largest step) per unit strain
  // Local error bound per step, relative to max(|y|, typical scale of y); each
  // output step is split adaptively until the Heun-Euler estimate meets it.
  // 0: fixed steps, no control (for convergence studies).
  double tolerance = 1e-7;
  // Floor on the reference isotropies S_sigma^I, S_F^I (docs/paper_notes.md, reversal): a
  // segment that starts at steady state (S = 0) then gets S_sigma = S/floor = 0,
  // a finite, fully plastic response, instead of 0/0.
  double isotropy_floor = 1e-3;
  // Bounds so that no path can run without end: output points per segment
  // (amount x steps_per_unit_strain) and Heun steps (accepted or rejected) over
  // the whole path. Beyond either: Error naming --path (or --steps-per-unit-strain).
  double max_output_points = 1e7;
  long max_steps = 100'000'000;
};

// The model with its reference isotropies: references are reset at the start
// of the path (treated as a relaxed state) and at every reversal of the sign of
// d eps_dev, so that the first response there is elastic (S_sigma = S_F = 1).
class IncrementalModel {
 public:
  IncrementalModel(IncrementalParameters parameters, IntegrationOptions options);

  // Sets the deviatoric direction (+1 or -1); resets the references if it
  // differs from the previous one or if none was set.
  void set_direction(const ModelState& state, int direction);
  int direction() const { return direction_; }

  // S = 1 - sign(d eps_dev) s_dev / s_dev^max and S_sigma = S / S_sigma^I;
  // S_F = (1 - sign(d eps_dev) F_dev / F_dev^max) / S_F^I.
  double stress_isotropy(const ModelState& state) const;
  double fabric_isotropy(const ModelState& state) const;

  // d(P*, sigma*_dev)/d(3 eps_v, eps_dev) of Eq. (delevolutionprop) in the
  // current direction: [[B, A_1 S_sigma], [A_2, Goct S_sigma]].
  Eigen::Matrix2d tangent_stiffness(const ModelState& state) const;

  const IncrementalParameters& parameters() const { return parameters_; }
  const IntegrationOptions& options() const { return options_; }

 private:
  double raw_stress_isotropy(const ModelState& state) const;
  double raw_fabric_isotropy(const ModelState& state) const;

  IncrementalParameters parameters_;
  IntegrationOptions options_;
  int direction_ = 0;
  double stress_reference_ = 1;  // S_sigma^I
  double fabric_reference_ = 1;  // S_F^I
};

struct PathPoint {
  double deviatoric_strain = 0;  // accumulated eps_dev
  double volumetric_strain = 0;  // accumulated 3 eps_v
  ModelState state;
  Moduli moduli;
};

// The lowest volume fraction at which the fitted relations hold: the larger of
// the nu_c of the compression branch (C*, phi_r) and of Eq. (B). At or below it
// C* = C0 + C1 (nu/nu_c - 1)^alpha has no real value and the model no moduli.
double lowest_volume_fraction(const IncrementalParameters& parameters);

// "dev:+0.4", as --path spells a segment.
std::string describe(const PathSegment& segment);

// Integrates Eq. (delevolutionprop) along the segments with Heun's method
// (explicit, order 2). Returns the initial point and one point per output step.
// Error for an initial nu at or below lowest_volume_fraction (the model holds
// for jammed states only), a segment that leaves that range or reaches P* <= 0
// (unjamming, named as the --path segment), a non-finite state, a segment with
// more than max_output_points, more than max_steps Heun steps in all, or a step
// that the error control cannot make small enough.
std::vector<PathPoint> integrate_path(IncrementalModel& model, const ModelState& initial,
                                      const std::vector<PathSegment>& path);

// The shear-series column layout (deviatoric_strain, scaled_pressure, ...).
Series path_series(const std::vector<PathPoint>& points);

}  // namespace anisogran::model
