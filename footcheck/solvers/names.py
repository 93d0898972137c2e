"""The method names (a leaf module, so that the spec can validate names without importing
the solvers). ``tests/test_registries.py`` checks that it equals the registry's keys."""

METHOD_NAMES: tuple[str, ...] = ("gsdf", "mdf", "spectrum", "allen-murray")
#: Methods that treat the stationary walker only.
STATIONARY_ONLY: tuple[str, ...] = ("spectrum", "allen-murray")
