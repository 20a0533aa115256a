"""Shared pure-Python helpers for the rover graph.

Exact-time synchroniser, message validation, scenario loading.
"""
