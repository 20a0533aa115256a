"""Terrain-and-dynamics simulator (eqs. 1-6, 44-45) and range/bearing sensor (39-40)."""
