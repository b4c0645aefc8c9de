"""The paper's moduli relations, evaluated for drawing lines in the figures with the fitted
parameters of `fit` (params.yaml) or the paper's values. The reference implementation is
lib/model/relations.cpp; these lines only draw its closed forms:
  Eq. (B)      B = p0 F_v/(g3 nu_c) [1 - 2 gamma_p x + x (1 - gamma_p x) dlnF_v/dx], x = ln(nu/nu_c)
  Eq. (A_1,2)  A = a B F_dev
  Eq. (iso_GB) (G/B)_ini = (G/B)_max [1 - exp(-(F_v - F_v^min)/F_v^alpha)]   (sign fixed, DESIGN 3)
  Eq. (G)      G = B [(G/B)_ini - g_I sigma*_dev F_dev]
"""

import numpy as np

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
        "GB_max": g("model.shear_modulus.ratio_max", "shear_modulus.ratio_max"),
        "Fv_min": g("model.shear_modulus.fabric_min", "shear_modulus.fabric_min"),
        "Fv_alpha": g("model.shear_modulus.fabric_scale", "shear_modulus.fabric_scale"),
        "g_I": g("model.shear_modulus.g_I", "shear_modulus.g_I"),
    }


PAPER_FIT = {k: common.PAPER[k] for k in
             ("p0", "gamma_p", "nu_c", "g3", "a_I", "a_II", "GB_max", "Fv_min", "Fv_alpha", "g_I")}


def require(values, names, source):
    missing = [n for n in names if values.get(n) is None]
    if missing:
        raise common.WorkflowDataError(f"{source}: fitted parameters missing: {missing}")


def bulk_modulus_along(nu, Fv, v):
    """Eq. (B) along a branch with F_v(nu): x = ln(nu/nu_c), dlnF_v/dx = nu dlnF_v/dnu.
    The measured ln F_v(x) is noisy row to row (finite N, dynamic rows), and Eq. (B) needs its
    derivative: it is smoothed by a cubic in x first, and the line drawn on an even grid."""
    nu, Fv = np.asarray(nu, float), np.asarray(Fv, float)
    order = np.argsort(nu)
    nu, Fv = nu[order], Fv[order]
    # Rows right at jamming (F_v jumps there) would dominate the cubic: start 1 % above nu_c.
    keep = (nu > 1.01 * v["nu_c"]) & (Fv > 0)
    nu, Fv = nu[keep], Fv[keep]
    if len(nu) < 3:
        return nu, np.full_like(nu, np.nan)
    coefficients = np.polyfit(np.log(nu / v["nu_c"]), np.log(Fv), 3)
    x = np.linspace(np.log(nu.min() / v["nu_c"]), np.log(nu.max() / v["nu_c"]), 200)
    Fv = np.exp(np.polyval(coefficients, x))
    slope = np.polyval(np.polyder(coefficients), x)
    B = v["p0"] * Fv / (v["g3"] * v["nu_c"]) * (
        1 - 2 * v["gamma_p"] * x + x * (1 - v["gamma_p"] * x) * slope)
    rising = slope > 0  # where the smoothed F_v grows with nu (a cubic may turn back at an end)
    return Fv[rising], B[rising]


def initial_ratio(Fv, v):
    return v["GB_max"] * (1 - np.exp(-(np.asarray(Fv) - v["Fv_min"]) / v["Fv_alpha"]))


def shear_modulus(B, Fv, S, Fdev, v):
    return np.asarray(B) * (initial_ratio(Fv, v) - v["g_I"] * np.asarray(S) * np.asarray(Fdev))


def evolution_at(params, nu):
    """s_dev^max, F_dev^max, beta_F of the shear series nearest to nu (model.shear_evolution),
    or None when fit wrote none."""
    rows = (params.get("model") or {}).get("shear_evolution") or []
    if not rows:
        return None
    best = min(rows, key=lambda r: abs(float(r["volume_fraction"]) - float(nu)))
    return {k: float(best[k]) for k in ("volume_fraction", "s_dev_max", "F_dev_max", "beta_F")}
