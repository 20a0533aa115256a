"""Dynamic-inversion controller (eqs. 7-20) with LQR gains."""
