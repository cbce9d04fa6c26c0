"""Extremes and restart tests (issue 7): a package, so that its
conftest.py does not shadow tests/conftest.py (imported as conftest)."""
