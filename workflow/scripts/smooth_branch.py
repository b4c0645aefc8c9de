"""smooth_branch: the unloading branch's F_v(nu) as predict --moduli-at needs it for Eq. (B).
Eq. (B) contains d ln F_v / d(-eps_v) = d ln F_v / d ln nu, and the measured ln F_v of a finite
packing is noisy row to row (dynamic rows, rattlers joining the network): it is smoothed by a cubic
in ln nu first and written on an even grid, with its analytic slope. Rows right at jamming (F_v
jumps there) would dominate the cubic, so the rows start 1 % above the fitted nu_c; grid points
where the cubic turns back (slope <= 0, possible at an end) are dropped."""

import sys

sys.path.insert(0, snakemake.scriptdir)  # noqa: F821
import common  # noqa: E402
import numpy as np  # noqa: E402
import relations  # noqa: E402

smk = common.smk_setup()
branch = common.read(smk.input.compression)
nu_c = relations.fitted(common.load_params(smk.input.fit), smk.input.fit)["nu_c"]
if nu_c is None:
    raise common.WorkflowDataError(f"{smk.input.fit}: no fitted nu_c (Eq. (B)) to smooth from")
nu, Fv = branch.col("nu"), branch.col("Fv")
keep = (nu > 1.01 * nu_c) & (Fv > 0)
if np.count_nonzero(keep) < 4:
    raise common.WorkflowDataError(
        f"{branch.path}: {np.count_nonzero(keep)} rows above 1.01 nu_c = {1.01 * nu_c:.4g} with "
        "F_v > 0; a cubic needs at least 4")
log_nu, log_Fv = np.log(nu[keep]), np.log(Fv[keep])
coefficients = np.polyfit(log_nu, log_Fv, 3)
grid = np.linspace(log_nu.min(), log_nu.max(), 200)
slope = np.polyval(np.polyder(coefficients), grid)
rising = slope > 0
common.write_series(
    smk.output[0],
    {common.COL.volume_fraction: np.exp(grid[rising]),
     common.COL.isotropic_fabric: np.exp(np.polyval(coefficients, grid[rising])),
     common.COL.isotropic_fabric_log_slope: slope[rising]},
    {},  # the registry's units
    {"smoothing": "cubic in ln(nu) of ln F_v, rows nu > 1.01 nu_c",
     "nu_c": f"{nu_c:.6g}", "rows_used": str(int(np.count_nonzero(keep)))},
    "workflow/smooth_branch", [smk.input.compression, smk.input.fit])
print(f"smoothed {np.count_nonzero(keep)} rows of {branch.path} into {np.count_nonzero(rising)} "
      f"grid points")
