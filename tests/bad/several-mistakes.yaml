# Bad aircraft file (tests/model/test_bad_files.py): five mistakes, all to be reported at once
name: Boeing 747-100
description: Cruise, 40,000 ft, Mach 0.8, stability axes (Etkin & Reid form)
source: Etkin & Reid (1996), Dynamics of Flight, 3rd ed., pp. 166 and 188
units: SI

reference:
  area: -511.0         # m^2
  span: 59.64          # m
  chrod: 8.324         # m

mass:
  weight: 2.83176e6    # N
  gravity: 9.81
  inertia:
    axes: stability
    Ixx: 0.247e8       # kg m^2
    Iyy: 0.449e8
    Izz: 0.673e8
    Ixz: -0.212e9

flight:
  altitude: 12192      # m (40,000 ft)
  speed: 235.9         # m/s
  mach: -0.8
  density: 0.3045      # kg/m^3

aero:
  axes: stability
  dimensional:
    X_u: -1.982e3
    X_w: 4.025e3
    Z_u: -2.595e4
    Z_w: -9.030e4
    Z_q: -4.524e5
    Z_u: -2.595e4
    Z_wdot: 1.909e3
    M_u: 1.593e4
    M_w: -1.563e5
    M_q: -1.521e7
    M_wdot: -1.702e4
    Y_v: -1.610e4
    L_v: -3.062e5
    L_p: -1.076e7
    L_r: 9.925e6
    N_v: 2.131e5
    N_p: -1.330e6
    N_r: -8.934e6
