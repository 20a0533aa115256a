"""The rough-terrain rover's bring-up.

Launcher, headless runner, MCAP recorder and player, figures, parameters and scenarios.
"""
