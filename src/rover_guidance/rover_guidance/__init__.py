"""Potential-field guidance (eqs. 21-28) with the moving sigmoid repulsive potential (32-36)."""
