"""Hydrodynamic coefficients of a hull: the water that moves with it and the waves it makes.

  coefficients  HydroCoefficients (added mass, radiation damping, wave excitation over frequency),
                moved to another roll axis; linear RAOs and natural periods from them
  strip         the built-in strip method: Frank's close-fit source method on each 2-D section
"""

from .coefficients import HydroCoefficients, linear_rao, natural_period
from .strip import section_contours, section_coefficients, strip_coefficients

__all__ = ["HydroCoefficients", "linear_rao", "natural_period", "section_contours", "section_coefficients",
           "strip_coefficients"]
