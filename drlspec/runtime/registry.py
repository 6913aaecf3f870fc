"""Registration points of the runtime's pieces (see :mod:`.protocols`).

A new piece is one module that registers a factory here:

* :data:`LEARNERS` — key: the learner's *config class*; factory ``(config, run) → Learner``;
* :data:`COORDINATIONS` — key: ``Coordination.kind``; factory ``(coordination, learners) →
  CoordinationScheme``;
* :data:`SOURCES` — key: ``RunConfig.action_source``; factory ``(run) → ActionSource``;
* :data:`WORLDS` — key: a world name; factory ``(**options) → World`` (worlds that are not
  generated modules, e.g. a pymunk simulation).

Built-in pieces register when :mod:`drlspec.runtime` is imported.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any, Generic, TypeVar

F = TypeVar("F", bound=Callable[..., Any])


class Registry(Generic[F]):
    """A small name → factory table with a helpful error for unknown names."""

    def __init__(self, what: str) -> None:
        self.what = what
        self._factories: dict[object, F] = {}

    def register(self, key: object, factory: F) -> F:
        """Register ``factory`` under ``key`` (replacing an earlier one); returns it."""
        self._factories[key] = factory
        return factory

    def get(self, key: object) -> F:
        """The factory registered under ``key``."""
        try:
            return self._factories[key]
        except KeyError:
            known = ", ".join(sorted(_name(k) for k in self._factories))
            raise KeyError(f"no {self.what} registered for {_name(key)!r} (known: {known})") from None

    def __contains__(self, key: object) -> bool:
        return key in self._factories

    def keys(self) -> list[object]:
        """Registered keys, in registration order."""
        return list(self._factories)


def _name(key: object) -> str:
    return key.__name__ if isinstance(key, type) else str(key)


LEARNERS: Registry[Callable[..., Any]] = Registry("learner")
COORDINATIONS: Registry[Callable[..., Any]] = Registry("coordination scheme")
SOURCES: Registry[Callable[..., Any]] = Registry("action source")
WORLDS: Registry[Callable[..., Any]] = Registry("world")


def build_learner(config: Any, run: Any) -> Any:
    """The learner of ``config`` (factory looked up by the config's class, then its bases)."""
    for cls in type(config).__mro__:
        if cls in LEARNERS:
            return LEARNERS.get(cls)(config, run)
    return LEARNERS.get(type(config))(config, run)
