"""study_scene: the base scene with one setting's time-step fraction and background damping."""
import os
import sys

sys.path.insert(0, snakemake.scriptdir)  # noqa: F821
import common  # noqa: E402
import yaml  # noqa: E402

smk = common.smk_setup()
with open(smk.input[0]) as f:
    scene = yaml.safe_load(f)
fraction = float(smk.wildcards.dt)
gamma_b = float(smk.wildcards.gb)
scene["name"] = f"{scene.get('name', 'scene')}_dt{smk.wildcards.dt}_gb{smk.wildcards.gb}"
scene.setdefault("time_step", {})["fraction_of_contact_duration"] = fraction
if gamma_b > 0:
    scene["background_damping"] = gamma_b
else:
    scene.pop("background_damping", None)  # a scene without the key has no background damping
os.makedirs(os.path.dirname(smk.output[0]), exist_ok=True)
temporary = f"{smk.output[0]}.tmp{os.getpid()}"
with open(temporary, "w") as f:
    f.write(f"# {os.path.basename(smk.input[0])} with time_step.fraction_of_contact_duration = "
            f"{fraction} and background_damping = {gamma_b} (accuracy study)\n")
    yaml.safe_dump(scene, f, sort_keys=False)
os.replace(temporary, smk.output[0])
print("wrote", smk.output[0])
