"""FIVE fuzzy rule interpolation over numpy arrays (core/five)."""

from ._core.five import FllRuleBase


def load_fll(path):
    """Reads an FLL rule base (docs/five.md, "Text formats") and compiles it for FIVE.

    rb.conclude(x) takes one observation (shape (d,), gives a float) or many (shape (n, d), gives
    an array of n conclusions); NaN is a don't care. rb.warnings lists the fuzzylite settings FIVE
    does not use.
    """
    return FllRuleBase(str(path))


__all__ = ["FllRuleBase", "load_fll"]
