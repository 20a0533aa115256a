"""Test harnesses shared by the test modules (not shipped in any package)."""
