"""Statistics: distance correlation, quintic fit, GPR, KL divergence."""
