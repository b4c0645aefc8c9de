# The paper's scene plus gravity (an effect the paper leaves out), to show how an
# optional effect is switched on: only the effects listed here enter the force loop.
name: gravity
contact:
  normal:
    law: linear_spring_dashpot   # Eq. (contactmodel): f^n = k delta + gamma d(delta)/dt
    stiffness: 1.0e8             # k [kg/s^2]
    damping: 1.0                 # gamma [kg/s]
background_damping: 0.1          # gamma_b [kg/s]
gravity: [0.0, 0.0, -9.81]       # g [m/s^2], acting on every particle as m g
time_step:
  fraction_of_contact_duration: 0.02   # dt = t_c,min / 50
