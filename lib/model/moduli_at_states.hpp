// The moduli relations of section 4.3 evaluated at given states, for drawing
// them beside measurements (the workflow's figures F10 and F13) and for users
// who want the model's moduli of their own states: predict --moduli-at.
#pragma once

#include "model/calibration.hpp"

namespace anisogran::model {

// Table moduli_param of the paper, with g3 = 1.22 and the (iso_GB) values of
// its text ((G/B)_max = 0.51, F_v^min = 4.2, F_v^alpha = 1.9): the paper's
// lines in our figures are drawn from these.
ModelParameters paper_table_parameters();

// For every row of `states` (non-dimensional columns, see checked_column), the
// columns of `states` followed by each relation whose inputs are all present,
// as columns and in the parameters (output names prefixed "model_", so that
// they never collide with measured moduli of the same states):
//   bulk_modulus                  Eq. (B): volume_fraction, isotropic_fabric,
//                                 isotropic_fabric_log_slope (d ln F_v / d(-eps_v))
//   first_anisotropy_ratio        Eq. (A_1)/B = a_I F_dev: deviatoric_fabric
//   second_anisotropy_ratio       Eq. (A_2)/B = a_II F_dev: deviatoric_fabric
//   initial_shear_to_bulk_ratio   Eq. (iso_GB): isotropic_fabric
//   shear_to_bulk_ratio           Eq. (G)/B: isotropic_fabric, scaled_deviatoric_stress,
//                                 deviatoric_fabric
// The ratios do not depend on where B comes from, so a measured B multiplies
// them as well as Eq. (B) does. Error naming the file when no relation can be
// evaluated, or when a state is outside a relation's domain (F_v <= 0, nu <= 0).
Series moduli_at_states(const ModelParameters& parameters, const SourcedSeries& states);

}  // namespace anisogran::model
