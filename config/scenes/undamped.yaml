# The paper's contact stiffness without any dissipation: gamma = 0 and no
# background damping, so that the total energy (kinetic + elastic) is conserved
# up to the integrator's error. Used by the energy-conservation tests.
name: undamped
contact:
  normal:
    law: linear_spring_dashpot   # Eq. (contactmodel) with gamma = 0: a pure spring, e = 1
    stiffness: 1.0e8             # k [kg/s^2]
    damping: 0.0                 # gamma [kg/s]
# background_damping omitted: off
time_step:
  fraction_of_contact_duration: 0.02   # dt = t_c,min / 50
