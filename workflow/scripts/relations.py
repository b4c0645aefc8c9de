"""The fitted parameters of `fit` (params.yaml) by name (the paper's are common.PAPER, by the
same names), for the figures' labels and straight lines. The relations themselves (Eqs. B,
iso_GB, G) are evaluated by the tools, once: `predict --moduli-at` (rule model_moduli,
lib/model/moduli_at_states.cpp) writes the lines that F10 and F13 draw."""

import common


def fitted(params, source):
    """The fitted values the figures use, by name; missing optional values are None."""
    g = lambda *paths, required=False: common.param(params, source, *paths, required=required)  # noqa: E731
    return {
        # fit's params.yaml (lib/model/parameters.cpp): model.<group>.<name>
        "p0": g("model.bulk_modulus.p0", "bulk_modulus.p0"),
        "gamma_p": g("model.bulk_modulus.gamma_p", "bulk_modulus.gamma_p"),
        "nu_c": g("model.bulk_modulus.nu_c", "bulk_modulus.nu_c"),
        "g3": g("model.bulk_modulus.g3", "model.compression.g3", "bulk_modulus.g3"),
        "a_I": g("model.a_I", "a_I"),
        "a_II": g("model.a_II", "a_II"),
        "shear_to_bulk_ratio_max": g("model.shear_modulus.ratio_max", "shear_modulus.ratio_max"),
        "isotropic_fabric_min": g("model.shear_modulus.fabric_min", "shear_modulus.fabric_min"),
        "isotropic_fabric_scale": g("model.shear_modulus.fabric_scale", "shear_modulus.fabric_scale"),
        "g_I": g("model.shear_modulus.g_I", "shear_modulus.g_I"),
    }


def require(values, names, source):
    missing = [n for n in names if values.get(n) is None]
    if missing:
        raise common.WorkflowDataError(f"{source}: fitted parameters missing: {missing}")
