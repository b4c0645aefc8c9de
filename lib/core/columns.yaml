# The column names and units of every series the tools write (measure, compress, shear, relax,
# probe, fit, predict) and of the tables the workflow's scripts add: the one source of these names
# (docs/format.md "Columns"). The build turns this file into the C++ constants
# anisogran::column::<name> (lib/CMakeLists.txt writes <build>/lib/generated/anisogran/columns.hpp);
# the workflow's scripts read it (workflow/scripts/columns.py); the tests check that no name is
# typed anywhere else (tests/workflow/check_columns.py).
#
# Strictly one entry per line (comments and blank lines aside), in one of three forms:
#   NAME: {unit: "UNIT", description: "TEXT"}     a column: unit "1" when non-dimensional
#   <SET>: {members: [NAME, NAME, ...]}            a set of columns listed above
#   PATTERN: {description: "TEXT"}                 a family: PATTERN holds one <SET>; it names the
#                                                  columns PATTERN with <SET> replaced by each
#                                                  member, in the member's unit, described as
#                                                  "TEXT: <the member's description>"
# NAME: lower case, digits and _; UNIT and TEXT without " and \. A line of another form fails the
# build's configure step with the line's number.

# --- a measurement: lib/measures/measure.cpp, every row of measure, compress, shear, relax -------
time: {unit: "s", description: "simulated time since the gas was generated"}
step: {unit: "1", description: "integration steps since the gas was generated"}
box_length_x: {unit: "m", description: "box length L_x"}
box_length_y: {unit: "m", description: "box length L_y"}
box_length_z: {unit: "m", description: "box length L_z"}
box_volume: {unit: "m^3", description: "box volume V"}
box_strain_x: {unit: "1", description: "accumulated true strain of axis x, compression positive"}
box_strain_y: {unit: "1", description: "accumulated true strain of axis y, compression positive"}
box_strain_z: {unit: "1", description: "accumulated true strain of axis z, compression positive"}
volumetric_strain: {unit: "1", description: "volumetric strain eps_v, the sum of the box strains (3 eps_iso), compression positive"}
deviatoric_strain: {unit: "1", description: "deviatoric strain eps_dev, Eq. (devQ) of the box strain"}
mean_radius: {unit: "m", description: "mean radius <r>"}
volume_fraction: {unit: "1", description: "volume fraction nu"}
particles: {unit: "1", description: "particles N"}
contacts: {unit: "1", description: "contacts M (twice the contact pairs)"}
contact_pairs: {unit: "1", description: "contact pairs N_c"}
contacts_m1: {unit: "1", description: "contacts of particles with one contact M1"}
contacts_m2: {unit: "1", description: "contacts of particles with two contacts M2"}
contacts_m3: {unit: "1", description: "contacts of particles with three contacts M3"}
particles_n4: {unit: "1", description: "particles with four or more contacts N4 (non-rattlers)"}
contacts_m4: {unit: "1", description: "contacts of the non-rattlers M4"}
contacts_m4p: {unit: "1", description: "contacts of the non-rattlers among non-rattlers M4'"}
coordination_number: {unit: "1", description: "coordination number C = M/N"}
corrected_coordination_number: {unit: "1", description: "corrected coordination number C* = M4/N4"}
reduced_coordination_number: {unit: "1", description: "reduced coordination number C*_p"}
rattler_fraction: {unit: "1", description: "rattler fraction phi_r = 1 - N4/N"}
stiffness_scale: {unit: "Pa", description: "the contact law's stress scale k* (k / (2 <r>) for the linear law)"}
stress_xx: {unit: "Pa", description: "stress sigma_xx, compression positive"}
stress_yy: {unit: "Pa", description: "stress sigma_yy, compression positive"}
stress_zz: {unit: "Pa", description: "stress sigma_zz, compression positive"}
stress_xy: {unit: "Pa", description: "stress sigma_xy"}
stress_yz: {unit: "Pa", description: "stress sigma_yz"}
stress_zx: {unit: "Pa", description: "stress sigma_zx"}
stress_eigenvalue_1: {unit: "Pa", description: "smallest eigenvalue of the stress"}
stress_eigenvalue_2: {unit: "Pa", description: "middle eigenvalue of the stress"}
stress_eigenvalue_3: {unit: "Pa", description: "largest eigenvalue of the stress"}
stress_antisymmetric_norm: {unit: "Pa", description: "Frobenius norm of the antisymmetric part of the stress, (sigma - sigma^T)/2: 0 without tangential forces"}
pressure: {unit: "Pa", description: "pressure P = tr(sigma)/3"}
deviatoric_stress: {unit: "Pa", description: "deviatoric stress sigma_dev, Eq. (devQ)"}
scaled_pressure: {unit: "1", description: "scaled pressure P* = P/k*"}
scaled_deviatoric_stress: {unit: "1", description: "scaled deviatoric stress sigma*_dev = sigma_dev/k*"}
stress_ratio: {unit: "1", description: "stress ratio s_dev = sigma*_dev/P* (0 when P* = 0)"}
fabric_xx: {unit: "1", description: "fabric F_xx, Eq. (fabriceq)"}
fabric_yy: {unit: "1", description: "fabric F_yy, Eq. (fabriceq)"}
fabric_zz: {unit: "1", description: "fabric F_zz, Eq. (fabriceq)"}
fabric_xy: {unit: "1", description: "fabric F_xy, Eq. (fabriceq)"}
fabric_yz: {unit: "1", description: "fabric F_yz, Eq. (fabriceq)"}
fabric_zx: {unit: "1", description: "fabric F_zx, Eq. (fabriceq)"}
fabric_eigenvalue_1: {unit: "1", description: "smallest eigenvalue of the fabric"}
fabric_eigenvalue_2: {unit: "1", description: "middle eigenvalue of the fabric"}
fabric_eigenvalue_3: {unit: "1", description: "largest eigenvalue of the fabric"}
isotropic_fabric: {unit: "1", description: "isotropic fabric F_v = tr F"}
deviatoric_fabric: {unit: "1", description: "deviatoric fabric F_dev, Eq. (devQ)"}
orientation_fabric_xx: {unit: "1", description: "orientation fabric F^o_xx, Eq. (scaledFabricdefn)"}
orientation_fabric_yy: {unit: "1", description: "orientation fabric F^o_yy, Eq. (scaledFabricdefn)"}
orientation_fabric_zz: {unit: "1", description: "orientation fabric F^o_zz, Eq. (scaledFabricdefn)"}
orientation_fabric_xy: {unit: "1", description: "orientation fabric F^o_xy, Eq. (scaledFabricdefn)"}
orientation_fabric_yz: {unit: "1", description: "orientation fabric F^o_yz, Eq. (scaledFabricdefn)"}
orientation_fabric_zx: {unit: "1", description: "orientation fabric F^o_zx, Eq. (scaledFabricdefn)"}
orientation_fabric_eigenvalue_1: {unit: "1", description: "smallest eigenvalue of the orientation fabric"}
orientation_fabric_eigenvalue_2: {unit: "1", description: "middle eigenvalue of the orientation fabric"}
orientation_fabric_eigenvalue_3: {unit: "1", description: "largest eigenvalue of the orientation fabric"}
deviatoric_orientation_fabric: {unit: "1", description: "deviatoric orientation fabric F^o_dev"}
normalized_fabric_eigenvalue_1: {unit: "1", description: "smallest eigenvalue of F / tr F, Eq. (fabricrelation)"}
normalized_fabric_eigenvalue_2: {unit: "1", description: "middle eigenvalue of F / tr F, Eq. (fabricrelation)"}
normalized_fabric_eigenvalue_3: {unit: "1", description: "largest eigenvalue of F / tr F, Eq. (fabricrelation)"}
g3: {unit: "1", description: "g3 = F_v / (nu C), Eq. (Fveqn)"}
kinetic_energy: {unit: "J", description: "kinetic energy"}
elastic_energy: {unit: "J", description: "elastic energy of the contacts"}
mean_overlap: {unit: "m", description: "mean overlap of the contacts"}
max_overlap: {unit: "m", description: "largest overlap"}
max_relative_overlap: {unit: "1", description: "largest overlap / min(r_i, r_j)"}

# --- columns after the measurement: compress, shear, the probe's path series ------------------
relaxed: {unit: "1", description: "1 where the row follows a relaxation that met its criteria, else 0"}
leg: {unit: "1", description: "shear leg, 0 the first (loading), counting turning points"}
probe_strain: {unit: "1", description: "strain of the probe path so far"}
half: {unit: "1", description: "half of a load-unload probe: 0 loading, 1 unloading"}
applied_strain: {unit: "1", description: "strain applied by the probe, with its sign"}

# --- probe table: lib/probes/probe_table.cpp, one row per probe (the reference columns first) ---
amplitude: {unit: "1", description: "probe amplitude |applied strain|"}
sign: {unit: "1", description: "sign of the applied strain, +1 or -1"}
strain_rate: {unit: "1/s", description: "strain rate of the probe"}
strain_steps: {unit: "1", description: "time steps of the straining"}
relax_steps: {unit: "1", description: "time steps of the relaxation after the straining"}
scaled_path_deviatoric_stress: {unit: "1", description: "path component of the scaled deviatoric stress, dev(sigma*):H0/|H0|"}
<response>: {members: [scaled_pressure, scaled_deviatoric_stress, scaled_path_deviatoric_stress, isotropic_fabric, deviatoric_fabric, corrected_coordination_number, reduced_coordination_number, contact_pairs]}
delta_<response>: {description: "change by the probe, probed minus reference"}
contacts_opened: {unit: "1", description: "contacts of the reference missing after the probe"}
contacts_closed: {unit: "1", description: "contacts after the probe missing in the reference"}
contacts_changed: {unit: "1", description: "1 if any contact opened or closed, else 0"}
residual_<response>: {description: "residual after the return to the reference box, unloaded minus reference"}
residual_contacts_opened: {unit: "1", description: "contacts of the reference missing after the return"}
residual_contacts_closed: {unit: "1", description: "contacts after the return missing in the reference"}
unloading_relax_steps: {unit: "1", description: "time steps of the relaxation after the return"}

# --- moduli table (probe --moduli), one row, and predict's path series ------------------------------
bulk_modulus: {unit: "1", description: "bulk modulus B / k*, Eq. (B)"}
first_anisotropy_modulus: {unit: "1", description: "first anisotropy modulus A_1 / k*, Eq. (A_1)"}
second_anisotropy_modulus: {unit: "1", description: "second anisotropy modulus A_2 / k*, Eq. (A_2)"}
octahedral_shear_modulus: {unit: "1", description: "octahedral shear modulus G^oct / k*, Eq. (G)"}
<modulus>: {members: [bulk_modulus, first_anisotropy_modulus, second_anisotropy_modulus, octahedral_shear_modulus]}
<modulus>_plus: {description: "from the positive probes alone"}
<modulus>_minus: {description: "from the negative probes alone"}
magnitude_<modulus>: {description: "from the magnitudes of the stress changes, not their path components"}
probe_steps: {unit: "1", description: "time steps of all four probes"}
linear_response_<modulus>: {description: "linear response of the reference's contact network"}
linear_response_magnitude_<modulus>: {description: "linear response, from the magnitudes of the stress changes"}

# --- predict --moduli-at: the input's columns, then the relations evaluated at each row ---------
model_bulk_modulus: {unit: "1", description: "Eq. (B) at the row's state"}
model_first_anisotropy_ratio: {unit: "1", description: "A_1/B = a_I F_dev, Eq. (A_1)"}
model_second_anisotropy_ratio: {unit: "1", description: "A_2/B = a_II F_dev, Eq. (A_2)"}
model_initial_shear_to_bulk_ratio: {unit: "1", description: "(G/B)_ini, Eq. (iso_GB)"}
model_shear_to_bulk_ratio: {unit: "1", description: "G/B, Eq. (G)"}

# --- fit --out-h5: one row per fitted parameter (the attribute rows names them) ------------------
value: {unit: "1", description: "fitted value"}
standard_error: {unit: "1", description: "standard error of the fitted value"}
n_points: {unit: "1", description: "data points of the fit"}
dof: {unit: "1", description: "degrees of freedom of the fit"}
reduced_chi2: {unit: "1", description: "reduced chi^2 of the fit"}
r_squared: {unit: "1", description: "coefficient of determination R^2"}
condition_number: {unit: "1", description: "condition number of the fit's Jacobian"}
flag: {unit: "1", description: "0 ok, 1 not converged, 2 ill-conditioned"}

# --- tables the workflow's scripts write (workflow/scripts) -------------------------------------
isotropic_fabric_log_slope: {unit: "1", description: "d ln F_v / d(-eps_v) along the compression branch (smooth_branch.py, read by predict --moduli-at)"}
target_strain: {unit: "1", description: "deviatoric strain eps_dev of the state a row was taken at (gather_path.py)"}
requested_amplitude: {unit: "1", description: "probe amplitude the workflow asked for (gather_probes.py)"}
requested_sign: {unit: "1", description: "probe sign the workflow asked for (gather_probes.py)"}
