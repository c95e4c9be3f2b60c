"""Power (eqs 3-4) and fuel (eqs 5-7) of the VT-CPFM-1 model."""
