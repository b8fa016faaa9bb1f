"""The one place where the model of a manipulator is chosen.

The library knows three models of the 3R manipulator: two of the orthogonal
family and the general 3R:

* :attr:`Model.FAMILY`, the paper's family ``r3 = 0``: ``det J = d4 F1 F2``
  factorises (Section 2), the singular set is two ``F2`` curves and up to two
  ``F1`` lines, and the parameter space has an exact CAD;
* :attr:`Model.OFFSET`, the offset ``r3 != 0`` (the paper's future work,
  Section 6): ``det J`` no longer factorises, and the singular set is made of
  arcs between folds (and, on ``d4^2 = d3^2 + r2^2``, a singular line);
* :attr:`Model.GENERAL`, any 3R (twists other than the paper's, or ``r4 !=
  0``): the DH product of :mod:`cuspidal.model.dh`.

Each layer that depends on the model (``singular``, ``features``, ...) states
what a model must provide as a :class:`typing.Protocol` and keeps one table
``Model -> implementation``; its algorithms call :func:`model_of` and never
test ``r3`` themselves.  A new model is a new member here and one
implementation per protocol.  A table that has no entry yet for a model is a
:class:`ModelTable`: asked for it, it raises :class:`ModelNotAvailable` (a
:class:`NotImplementedError` saying what is missing), never a wrong answer.
"""
from __future__ import annotations

from enum import Enum

from cuspidal.model.kinematics import Manipulator

__all__ = ["Model", "model_of", "ModelNotAvailable", "ModelTable"]


class Model(Enum):
    """The models of the library (see the module docstring)."""

    FAMILY = "the paper's family, r3 = 0"
    OFFSET = "the offset family, r3 != 0"
    GENERAL = "a general 3R manipulator"


class ModelNotAvailable(NotImplementedError):
    """An algorithm has no implementation yet for the model of a manipulator."""


class ModelTable(dict):
    """A table ``Model -> implementation`` that names what is missing.

    Examples
    --------
    >>> t = ModelTable("the cusp points", {Model.FAMILY: 1})
    >>> t[Model.GENERAL]
    Traceback (most recent call last):
    ...
    cuspidal.model.choice.ModelNotAvailable: the cusp points: not yet available for a general 3R manipulator
    """

    def __init__(self, what: str, entries: dict) -> None:
        super().__init__(entries)
        self.what = what

    def __missing__(self, model: Model):
        raise ModelNotAvailable(f"{self.what}: not yet available for {model.value}")


def model_of(m: Manipulator) -> Model:
    """The model of ``m``: :attr:`Model.GENERAL` for twists other than the paper's or
    ``r4 != 0``; else :attr:`Model.FAMILY` for ``r3 = 0``, :attr:`Model.OFFSET` otherwise.

    Examples
    --------
    >>> model_of(Manipulator(1.0, 2.0, 0.5)), model_of(Manipulator(1.0, 2.0, 0.5, 0.3))
    (<Model.FAMILY: "the paper's family, r3 = 0">, <Model.OFFSET: 'the offset family, r3 != 0'>)
    """
    if m.is_general:
        return Model.GENERAL
    return Model.FAMILY if m.r3 == 0.0 else Model.OFFSET
