"""A goal's task, grounded once: later replans rewrite only the initial state of its SAS task.

Fast Downward's translator grounds the PDDL task from its initial state: it keeps the atoms
and operators that are relaxed-reachable from it, prunes the values of each variable that its
domain transition graph cannot reach from the initial value, and compiles constant atoms away.
A replan in this system changes only the state (a person moved the can, reopened the door);
objects, static facts and the goal stay. Translating again costs 13-120 ms (household to 16
objects); rewriting the ``begin_state`` block of the grounded task costs well under one.

The rewrite is sound when every atom of the new state is represented in the grounded task, or
is a constant atom it was grounded with. Then everything reachable from the new state was
reachable from the old one (relaxed reachability and DTG reachability are both transitive), so
no operator or value the new state needs was pruned. Otherwise, or if the new state puts two
values on one variable (it breaks an invariant proven from the old one), :meth:`GroundedTask.
rewrite` returns ``None`` and the caller translates afresh. The task must be translated with
``--keep-unimportant-variables``: relevance pruning drops atoms the goal does not depend on
(where the can stands, for a goal about the door), and those are exactly the atoms a person
changes.
"""

from __future__ import annotations

from dataclasses import dataclass

from fast_downward.translate.pddl_parser.lisp_parser import parse_nested_list

__all__ = ["GroundedTask", "ProblemKey", "problem_key"]

ProblemKey = str
"""What identifies a grounding: the problem without its name and its initial state."""


def _atom(literal: list) -> str:
    """``["on", "tea_can", "desk"]`` -> ``"on(tea_can, desk)"``, as the SAS file names atoms."""
    return f"{literal[0]}({', '.join(literal[1:])})"


def problem_key(problem: str) -> tuple[ProblemKey, frozenset[str]]:
    """The problem's grounding key and its initial state's atoms.

    Raises the translator's ``ParseError`` on text that is not a PDDL problem."""
    tree = parse_nested_list(problem.splitlines())
    init: frozenset[str] = frozenset()
    rest = []
    for item in tree:
        if isinstance(item, list) and item and item[0] == ":init":
            init = frozenset(_atom(lit) for lit in item[1:] if lit and lit[0] != "=")
        elif isinstance(item, list) and item and item[0] == "problem":
            continue
        else:
            rest.append(item)
    return repr(rest), init


@dataclass(frozen=True)
class _Variable:
    axiom_layer: int  # -1 for a state variable; a derived one takes its default initially
    atoms: tuple[str, ...]  # per value: the atom it asserts, "" for a negation or none-of-those
    negative: int | None  # the value meaning "none of its atoms holds", if it has one


@dataclass(frozen=True)
class GroundedTask:
    """A translated SAS task, split around its initial state."""

    head: str  # the file up to and including "begin_state"
    tail: str  # from "end_state" on
    variables: tuple[_Variable, ...]
    initial_values: tuple[int, ...]
    grounded_from: frozenset[str]  # the initial state's atoms it was translated with
    represented: frozenset[str]  # the atoms its state variables' values assert

    @classmethod
    def parse(cls, sas: str, grounded_from: frozenset[str]) -> GroundedTask:
        """The translator's trivial task (the goal true or proved false from that state: one
        variable, of the atoms ``dummy(val1)`` and ``dummy(val2)``) is a grounding like
        another: it represents none of the state's atoms, so it is reused for that state
        alone."""
        lines = sas.splitlines()
        variables = []
        i = 0
        while lines[i] != "begin_state":
            if lines[i] == "begin_variable":
                layer, count = int(lines[i + 2]), int(lines[i + 3])
                values = lines[i + 4 : i + 4 + count]
                atoms = tuple(v[len("Atom ") :] if v.startswith("Atom ") else "" for v in values)
                negative = next((k for k, a in enumerate(atoms) if not a), None)
                variables.append(_Variable(layer, atoms, negative))
                i += 4 + count
            else:
                i += 1
        start = i + 1
        end = lines.index("end_state", start)
        represented = frozenset(a for v in variables if v.axiom_layer < 0 for a in v.atoms if a)
        return cls(
            head="\n".join(lines[:start]),
            tail="\n".join(lines[end:]),
            variables=tuple(variables),
            initial_values=tuple(int(v) for v in lines[start:end]),
            grounded_from=grounded_from,
            represented=represented,
        )

    def rewrite(self, state: frozenset[str]) -> str | None:
        """The SAS task with ``state`` (atoms as in :func:`problem_key`) as its initial state;
        ``None`` if the grounding does not cover it."""
        if (state ^ self.grounded_from) - self.represented:
            return None  # a constant atom changed, or an atom the grounding pruned holds now
        values = []
        for variable, initial in zip(self.variables, self.initial_values, strict=True):
            if variable.axiom_layer >= 0:
                values.append(initial)
                continue
            true = [k for k, atom in enumerate(variable.atoms) if atom and atom in state]
            if len(true) > 1:
                return None
            if true:
                values.append(true[0])
            elif variable.negative is not None:
                values.append(variable.negative)
            else:
                return None  # exactly one of its atoms must hold, and none does
        return "\n".join([self.head, *map(str, values), self.tail]) + "\n"
