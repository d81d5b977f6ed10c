"""motionsim: simulation of motion, after Stephen P. Smith's BYTE series (1977-78)."""

__version__ = "0.1.0"

from .core.simulate import simulate  # noqa: E402,F401
