"""realization_mean: files (series or tables) averaged over the realizations of the run (config
key `realizations`, rules/ensemble.smk; params.means: mean file, the realizations' files, along
for each). Every column is the realizations' mean, and <column>_standard_error beside it is the
standard error of that mean (standard deviation with ddof = 1 over sqrt(n)); the attributes are
the first realization's plus `realizations` (their files, one a line), `along` and
`realization_count`.

along = a column: series of driven runs, which follow the same imposed strain path (eps_dev of
the shear and cyclic tests, nu of the unloading branch, the applied strain of a load-unload
probe) but need not share their rows or times (the time step follows each packing's smallest
pair, relaxations on the way take their own time): each realization is interpolated at the
first one's path coordinates (accumulated |change| of that column) within the span all cover.
along = rows: tables with the same rows in every realization (path tables, gathered probes, the
model's series), checked."""

import sys

sys.path.insert(0, snakemake.scriptdir)  # noqa: F821
import common  # noqa: E402
import numpy as np  # noqa: E402

smk = common.smk_setup()


def mean(output, inputs, along):
    """Writes the mean of the realizations' files `inputs` to `output`."""
    members = [common.read(p) for p in inputs]
    first = members[0]
    for m in members[1:]:
        if m.names != first.names:
            raise common.WorkflowDataError(f"{m.path}: columns differ from {first.path}")
    if along != "rows":
        end = min(float(common.path_coordinate(m.col(along))[-1]) for m in members)
        at = common.path_coordinate(first.col(along))
        members = [m.resampled(along, at[at <= end]) for m in members]
    else:
        for m in members[1:]:
            if m.rows != first.rows:
                raise common.WorkflowDataError(f"{m.path}: {m.rows} rows, {first.path} {first.rows}")
    columns, units = {}, {}
    for name in first.names:
        values = np.array([m.columns[name] for m in members])
        columns[name], units[name] = values.mean(axis=0), first.units[name]
        columns[name + common.ERROR_SUFFIX] = common.standard_error(values)
        units[name + common.ERROR_SUFFIX] = first.units[name]
    attributes = dict(first.attrs)
    attributes.update({"realizations": "\n".join(inputs), "along": along,
                       "realization_count": len(members)})
    common.write_series(output, columns, units, attributes, "workflow/realization_mean", inputs)
    print(f"mean of {len(members)} realizations, {len(columns[first.names[0]])} rows: {output}")


for output, inputs, along in smk.params.means:
    mean(output, inputs, along)
