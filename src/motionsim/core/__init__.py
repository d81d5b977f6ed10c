"""The seed's technique as a library; knows nothing of rockets or boats."""

from .methods import METHODS, get_method  # noqa: F401
from .simulate import simulate  # noqa: F401
