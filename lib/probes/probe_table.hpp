// The tables the probe tool writes (docs/probes.md), so that downstream tools (fit, plots) need
// nothing but them: every row repeats the reference state's measures next to the probe's.
#pragma once

#include <vector>

#include "core/series.hpp"
#include "probes/linear_response.hpp"
#include "probes/strain_probe.hpp"

namespace anisogran {

// One row per probe: the reference columns (deviatoric_strain, volume_fraction,
// isotropic_fabric, deviatoric_fabric, scaled_pressure, scaled_deviatoric_stress,
// corrected_coordination_number, reduced_coordination_number), then amplitude, sign,
// applied_strain, strain_rate, strain_steps, relax_steps, relaxed, the delta_* responses and
// contacts_opened, contacts_closed, contacts_changed; for load-unload probes also the residual_*
// responses after the return to the reference box and unloading_relax_steps. Throws Error if
// some results are load-unload probes and others are not, or if they differ in mode.
Series probe_table(const StrainProbe& probe, const std::vector<ProbeResult>& results);

// One row: the reference columns, amplitude, the moduli of Eq. (eqnarray:moduli) from the
// central difference (bulk_modulus, first_anisotropy_modulus, second_anisotropy_modulus,
// octahedral_shear_modulus), the same with suffix _plus and _minus, contacts_changed,
// probe_steps (all steps of the four probes), and, when `linear` is given, the same four with
// prefix linear_response_.
Series moduli_table(const StrainProbe& probe, const ProbeModuli& moduli,
                    const LinearResponse* linear);

}  // namespace anisogran
