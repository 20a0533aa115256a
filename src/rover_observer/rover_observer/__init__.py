"""DAC disturbance observer (eqs. 29-31) and rough-terrain detector."""
