"""The input spec: YAML text (positions kept) -> validated pydantic models."""

from footcheck.spec.loader import Problem, SpecError, load_spec, locate
from footcheck.spec.models import Spec

__all__ = ["Problem", "Spec", "SpecError", "load_spec", "locate"]
