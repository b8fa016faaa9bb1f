"""The one place where the model of a manipulator is chosen.

The library knows two models of the orthogonal 3R manipulator:

* :attr:`Model.FAMILY`, the paper's family ``r3 = 0``: ``det J = d4 F1 F2``
  factorises (Section 2), the singular set is two ``F2`` curves and up to two
  ``F1`` lines, and the parameter space has an exact CAD;
* :attr:`Model.OFFSET`, the offset ``r3 != 0`` (the paper's future work,
  Section 6): ``det J`` no longer factorises, and the singular set is made of
  arcs between folds (and, on ``d4^2 = d3^2 + r2^2``, a singular line).

Each layer that depends on the model (``singular``, ``features``, ...) states
what a model must provide as a :class:`typing.Protocol` and keeps one table
``Model -> implementation``; its algorithms call :func:`model_of` and never
test ``r3`` themselves.  A new model is a new member here and one
implementation per protocol.
"""
from __future__ import annotations

from enum import Enum

from cuspidal.model.kinematics import Manipulator

__all__ = ["Model", "model_of"]


class Model(Enum):
    """The models of the library (see the module docstring)."""

    FAMILY = "the paper's family, r3 = 0"
    OFFSET = "the offset family, r3 != 0"


def model_of(m: Manipulator) -> Model:
    """The model of ``m``: :attr:`Model.FAMILY` for ``r3 = 0``, else :attr:`Model.OFFSET`.

    Examples
    --------
    >>> model_of(Manipulator(1.0, 2.0, 0.5)), model_of(Manipulator(1.0, 2.0, 0.5, 0.3))
    (<Model.FAMILY: "the paper's family, r3 = 0">, <Model.OFFSET: 'the offset family, r3 != 0'>)
    """
    return Model.FAMILY if m.r3 == 0.0 else Model.OFFSET
