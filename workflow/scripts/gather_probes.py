"""gather_probes: the one-row probe files of one state and mode (one per amplitude and sign)
into one series, rows sorted by amplitude then sign, with the requested amplitude and sign
(from the file names) as extra columns requested_amplitude, requested_sign."""

import os
import sys

sys.path.insert(0, snakemake.scriptdir)  # noqa: F821
import common  # noqa: E402

smk = snakemake  # noqa: F821
common.start(smk)

rows, names, units = [], None, {}
for path in smk.input:
    s = common.read(path)
    if names is None:
        names, units = list(s.names), dict(s.units)
    elif s.names != names:
        raise common.WorkflowDataError(f"{path}: columns differ from {smk.input[0]}")
    stem = os.path.basename(path)[: -len(".h5")]
    sign = {"pos": 1.0, "neg": -1.0}[stem[:3]]
    amplitude = float(stem[3:])
    for r in range(s.rows):
        rows.append((amplitude, sign, {n: s.columns[n][r] for n in names}))
if not rows:
    raise common.WorkflowDataError(f"{smk.output[0]}: no probes to gather (empty amplitude list)")
rows.sort(key=lambda t: (t[0], t[1]))
columns = {common.COL.requested_amplitude: [r[0] for r in rows],
           common.COL.requested_sign: [r[1] for r in rows]}
for n in names:
    if n not in columns:
        columns[n] = [r[2][n] for r in rows]
common.write_series(
    smk.output[0], columns, units,
    {"mode": smk.wildcards.mode, "volume_fraction": smk.wildcards.nu,
     "state_deviatoric_strain": smk.wildcards.eps},
    "workflow/gather_probes", list(smk.input),
)
print(f"gathered {len(rows)} rows from {len(smk.input)} files into {smk.output[0]}")
