"""Walking-load models: pure functions and small frozen dataclasses, SI units."""

from footcheck.loads.walking import (
    Harmonic,
    SpeedTable,
    WalkingLoad,
    murray_table2,
    murray_table3,
)

__all__ = ["Harmonic", "SpeedTable", "WalkingLoad", "murray_table2", "murray_table3"]
