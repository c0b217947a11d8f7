"""The bottom layer: the vocabulary in which every layer's spec checks its fields.

``sim``, ``grounding``, ``learner``, ``agent`` and the application declare each
spec field's constraints once, in its annotation, and call
:func:`spec.fields.check_fields`; a bad field is a :class:`spec.fields.BadField`
wherever it is found. This layer imports nothing of ours, so every other layer
may import it.
"""

from spec.fields import (
    BadField,
    Fraction,
    NonEmpty,
    NonNegativeFloat,
    NonNegativeInt,
    OneOf,
    PositiveFloat,
    PositiveInt,
    check_fields,
)

__all__ = [
    "BadField",
    "Fraction",
    "NonEmpty",
    "NonNegativeFloat",
    "NonNegativeInt",
    "OneOf",
    "PositiveFloat",
    "PositiveInt",
    "check_fields",
]
