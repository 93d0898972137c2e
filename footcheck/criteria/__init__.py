"""Comfort criteria: limits as data with their source, and the check value-vs-limit."""

from footcheck.criteria.check import CheckResult, check
from footcheck.criteria.limits import CRITERIA, Criterion, user_limit

__all__ = ["CRITERIA", "CheckResult", "Criterion", "check", "user_limit"]
