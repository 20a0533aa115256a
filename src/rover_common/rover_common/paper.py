"""Values printed in the paper that more than one node's ParamSpecs use (pure).

Each is a ParamSpec default of several nodes (the simulator's model and the controller's,
every node's period), so it is written once, here; the ParamSpecs name it.
"""
from __future__ import annotations

DT_S = 0.09              # control/sampling period dT [s] (Table II)
MASS_KG = 0.480          # rover mass m [kg] (Table I)
INERTIA_KGM2 = 0.00594   # yaw inertia J [kg m^2] (Table I)
HALF_GAUGE_B_M = 0.055   # half track gauge b [m] (Table I: 2b = 0.110)
