"""gather_path: the states along the shear path of one nu as one table, one row per eps_dev
snapshot -- the "moduli table per volume fraction" that `fit --moduli` reads. Columns: every
column of the moduli file (probe --moduli), then every column of the relaxed state's measurement
that the moduli file lacks (unprefixed: the probed, relaxed state), target_strain (the snapshot's
eps_dev), and every column of the measurement before relaxation as unrelaxed_<name>."""

import sys

sys.path.insert(0, snakemake.scriptdir)  # noqa: F821
import common  # noqa: E402

smk = common.smk_setup()

strains = list(smk.params.strains)
groups = {"moduli": list(smk.input.moduli), "relaxed": list(smk.input.relaxed),
          "unrelaxed": list(smk.input.unrelaxed)}
tables = {}
for prefix, files in groups.items():
    if len(files) != len(strains):
        raise common.WorkflowDataError(f"{prefix}: {len(files)} files for {len(strains)} strains")
    tables[prefix] = [common.read(p) for p in files]
    for t in tables[prefix]:
        if t.rows != 1:
            raise common.WorkflowDataError(f"{t.path}: expected one row, found {t.rows}")
        if t.names != tables[prefix][0].names:
            raise common.WorkflowDataError(f"{t.path}: columns differ from {tables[prefix][0].path}")

columns, units = {}, {}


def add(name, prefix, source):
    columns[name] = [float(t.columns[source][0]) for t in tables[prefix]]
    units[name] = tables[prefix][0].units.get(source, "1")


for n in tables["moduli"][0].names:
    add(n, "moduli", n)
for n in tables["relaxed"][0].names:
    if n not in columns:
        add(n, "relaxed", n)
columns[common.COL.target_strain] = strains
for n in tables["unrelaxed"][0].names:
    add(f"unrelaxed_{n}", "unrelaxed", n)
inputs = [p for files in groups.values() for p in files]
common.write_series(smk.output[0], columns, units,
                    {"volume_fraction": str(smk.params.nu), "polydispersity": smk.wildcards.w},
                    "workflow/gather_path", inputs)
print(f"gathered {len(strains)} states into {smk.output[0]}")
