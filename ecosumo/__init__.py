"""ecosumo: personal driving style and fuel economy over real commute traffic, simulated with SUMO.

Implements and extends Y. Ma and J. Wang, "Personalized Driving Behaviors and Fuel Economy over
Realistic Commute Traffic: Modeling, Correlation, and Prediction".
"""

__version__ = "0.1.0"
