"""Launcher, headless runner, MCAP recorder/player, figures, parameters and scenarios of the rough-terrain rover."""
