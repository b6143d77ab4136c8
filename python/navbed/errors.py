"""navbed's exceptions: bad input, with every problem navbed found in it."""

from typing import List, NamedTuple


class Problem(NamedTuple):
    """One problem: where (file, 1-based line and column, 0 when unknown), which field
    (a dotted path), the value as written, and the rule it breaks."""

    file: str
    line: int
    column: int
    field: str
    value: str
    rule: str


class InputError(ValueError):
    """Bad input (an action, a flag, a file): ``str(error)`` is navbed's one-line-per-problem
    message, ``error.problems`` the same as :class:`Problem` tuples."""

    def __init__(self, message: str, problems=()):
        super().__init__(message)
        self.problems: List[Problem] = [Problem(*p) for p in problems]

    @property
    def file(self) -> str:
        """The first problem's file."""
        return self.problems[0].file if self.problems else ""

    @property
    def line(self) -> int:
        """The first problem's line (0 when unknown)."""
        return self.problems[0].line if self.problems else 0

    @property
    def field(self) -> str:
        """The first problem's field."""
        return self.problems[0].field if self.problems else ""

    @property
    def rule(self) -> str:
        """The first problem's rule."""
        return self.problems[0].rule if self.problems else ""


class ScenarioError(InputError):
    """A scenario (or its map, or an override) that does not validate: the messages of
    ``navbed validate``, which exits 2 on the same file."""
