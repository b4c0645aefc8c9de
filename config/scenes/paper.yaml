# The paper's scene (Kumar, Luding & Magnanimo 2014, section 2): frictionless
# spheres, linear spring-dashpot normal contacts, background damping, no gravity.
# Units are SI. Keys are checked: an unknown key or a non-physical value is an error.
name: paper
contact:
  normal:
    law: linear_spring_dashpot   # Eq. (contactmodel): f^n = k delta + gamma d(delta)/dt
    stiffness: 1.0e8             # k [kg/s^2]
    damping: 1.0                 # gamma [kg/s]; e = 0.926 for an average pair, 0.804 for the smallest
background_damping: 0.1          # gamma_b [kg/s]: f_b = -gamma_b v on every particle; omit to switch off
# gravity: [0, 0, -9.81]         # [m/s^2]; omitted: the paper has none
time_step:
  # dt = fraction * t_c of the smallest pair (r_min = 0.5 mm for w = 3: t_c = 0.2279 us),
  # i.e. dt = t_c,min / 50 = 4.56 ns.
  fraction_of_contact_duration: 0.02
