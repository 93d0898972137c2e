"""The input spec: YAML text (positions kept) -> validated pydantic models."""

from footcheck.spec.loader import InputProblem, SpecError, load_spec, locate, locate_all
from footcheck.spec.models import Spec

__all__ = ["InputProblem", "Spec", "SpecError", "load_spec", "locate", "locate_all"]
