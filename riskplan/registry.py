"""One registry for every family of named parts (predictors, planners, data sources, evaluation methods, commands).

Each entry owns its factory, its config model and the label result tables show. Factories are registered by a
decorator next to where they are defined or in the family's registry module; heavy imports stay inside the factory
bodies, so listing a family costs nothing.

>>> PLANNERS = Registry[Planner]("planner")
>>> @PLANNERS.register("mpcc", label="MPCC", config=MPCCConfig)
... def _make_mpcc(config, context): ...
>>> PLANNERS.get("mpcc").factory(config, context)
"""

from __future__ import annotations

from collections.abc import Callable, Iterator
from dataclasses import dataclass
from typing import Any, Generic, TypeVar

from pydantic import BaseModel

from riskplan.errors import UserError

T = TypeVar("T")
F = TypeVar("F", bound=Callable[..., Any])


@dataclass(frozen=True)
class Entry(Generic[T]):
    """One registered part: ``factory(...) -> T``, the pydantic model of its options (None: it takes none) and its
    label in result tables."""

    name: str
    label: str
    factory: Callable[..., T]
    config: type[BaseModel] | None = None


class Registry(Generic[T]):
    """Named entries of one family; an unknown name is a one-line ``UserError`` listing the known ones."""

    def __init__(self, family: str) -> None:
        self.family = family
        self._entries: dict[str, Entry[T]] = {}

    def register(self, name: str, *, label: str | None = None,
                 config: type[BaseModel] | None = None) -> Callable[[F], F]:
        """Decorator: register ``factory`` under ``name`` (label defaults to the name)."""

        def add(factory: F) -> F:
            if name in self._entries:
                raise ValueError(f"{self.family} {name!r} is registered twice")
            self._entries[name] = Entry(name, label or name, factory, config)
            return factory

        return add

    def get(self, name: str) -> Entry[T]:
        """The entry ``name``; unknown names are a UserError."""
        try:
            return self._entries[name]
        except KeyError:
            known = ", ".join(sorted(self._entries)) or "none registered"
            raise UserError(f"unknown {self.family} {name!r}: choose one of {known}") from None

    def build(self, name: str, *args: Any, **kwargs: Any) -> T:
        """``get(name).factory(*args, **kwargs)``."""
        return self.get(name).factory(*args, **kwargs)

    def label(self, name: str) -> str:
        """The entry's table label; an unregistered name labels itself."""
        entry = self._entries.get(name)
        return entry.label if entry else name

    def names(self) -> list[str]:
        """Registered names in registration order."""
        return list(self._entries)

    def __contains__(self, name: object) -> bool:
        return name in self._entries

    def __iter__(self) -> Iterator[Entry[T]]:
        return iter(self._entries.values())
