"""Shared pure-Python helpers for the rover graph: exact-time synchroniser, message validation, scenario loading."""
