"""footcheck: vertical walking-comfort design checks for footbridges.

footcheck predicts the peak vertical acceleration of a footbridge under one walking
pedestrian with the four methods of the reference paper (GSDF, MDF, pseudo-force
response spectrum, Allen-Murray) and compares it with comfort limits of codes and
guidelines. It is *not* a general finite-element package and does not treat lateral
vibration, lock-in or crowd synchronisation.
"""

__version__ = "0.1.0"
