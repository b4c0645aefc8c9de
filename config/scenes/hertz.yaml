# The paper's scene with Hertz's normal law instead of the linear spring-dashpot: frictionless
# spheres, f^n = k_n delta^(3/2) + alpha sqrt(m' k_n) delta^(1/4) d(delta)/dt with
# k_n = (4/3) E* sqrt(R') and Tsuji's damping alpha(e) (docs/contact_laws.md), background damping,
# no gravity. Units are SI. Keys are checked: an unknown key or a non-physical value is an error.
name: hertz
contact:
  normal:
    law: hertz
    # E [Pa] and nu: E* = E / (2 (1 - nu^2)) = 7.08e11 Pa, chosen so that the contact stiffness
    # df/d(delta) = 2 E* sqrt(R' delta) is the paper's k = 1e8 N/m for the average pair
    # (R' = 0.5 mm) at delta = 1e-5 m (1 % of <r>): the time scales and pressures stay those of
    # the paper's scene, and so do the workflow's quasi-static rates.
    youngs_modulus: 1.36e12
    poisson_ratio: 0.2
    restitution_coefficient: 0.9   # e, the same for every pair and speed (sets alpha = 0.0749)
    # v [m/s] of the collision whose t_c sets the time step (and FIRE's largest step, 0.2 t_c):
    # the smallest pair (r = 0.5 mm) hitting at 635 m/s reaches delta = 5e-5 m, 10 % of its
    # radius, the mean overlap of the densest states (nu = 0.81: <delta> = 0.1 <r>); t_c = 0.23 us,
    # the paper scene's. At 36 m/s (delta = 1 %) FIRE's step was unstable at nu = 0.81.
    impact_speed: 635.0
background_damping: 0.1          # gamma_b [kg/s]: f_b = -gamma_b v on every particle; omit to switch off
time_step:
  fraction_of_contact_duration: 0.02   # dt = t_c,min / 50
