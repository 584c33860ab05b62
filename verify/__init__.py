"""snmotion.verify: the mpmath reference solver of problem (1), seeded instance
generators, and the JSON command line (``snmotion``)."""
from .problem import Problem, ProblemError, parse_problem
from .reference import decompose, solve
from .result import CASES, REASONS, Candidate, Family, FamilyError, Result, Solution, check_solution

__all__ = ["solve", "decompose", "Problem", "ProblemError", "parse_problem", "Result", "Solution", "Family",
           "FamilyError", "Candidate", "check_solution", "CASES", "REASONS"]
