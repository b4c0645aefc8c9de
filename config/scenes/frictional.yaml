# The paper's scene with Coulomb friction: spheres with the linear spring-dashpot normal law and
# a linear tangential spring-dashpot with history and a Coulomb limit (mu = 0.3), background
# damping, no gravity (docs/contact_laws.md, "Tangential law"). Units are SI. Keys are checked:
# an unknown key or a non-physical value is an error. The engine then integrates angular
# velocities, and states are written in format version 2 with their contact history
# (docs/format.md). The linear response is not computed for it (probe --moduli runs without).
name: frictional
contact:
  normal:
    law: linear_spring_dashpot   # Eq. (contactmodel): f^n = k delta + gamma d(delta)/dt
    stiffness: 1.0e8             # k [kg/s^2]
    damping: 1.0                 # gamma [kg/s]
  tangential:
    law: linear_spring_dashpot_coulomb   # f_t = -k_t xi - gamma_t v_t, |f_t| <= mu |f^n|
    # k_t = (2/7) k: the sticking tangential oscillation of a pair (spring against the tangential
    # mass m_t = 2/7 m', rotation included) has the undamped normal one's period, so the time
    # step (fraction * the shorter of the two) is the paper scene's, 0.25 % shorter (the normal
    # dashpot lengthens t_c a little).
    stiffness: 2.857142857142857e7      # k_t [kg/s^2]
    damping: 0.2857142857142857         # gamma_t [kg/s] = (2/7) gamma: the same damping ratio
    # mu. 0.3 was chosen while the engine's blow-up guard stood at 0.5 of the smaller radius,
    # which mu = 0.5 tripped in config/tiny.yaml's nu = 0.75 and 0.812 shears (overlaps of 0.48
    # after its fast compression): a false alarm of a stable packing, since removed (the guard is
    # at 1, docs/hard_cases.md). Kept, so that the frictional results stay comparable.
    friction_coefficient: 0.3
background_damping: 0.1          # gamma_b [kg/s]: f_b = -gamma_b v on every particle; omit to switch off
time_step:
  fraction_of_contact_duration: 0.02   # dt = t_c,min / 50
