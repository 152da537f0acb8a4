"""ethoarena for Python: FIVE rule interpolation, FRIQ-learning with Gymnasium-style environments,
and the in-process Strange Situation Test (docs/python.md).

    import ethoarena
    rb = ethoarena.five.load_fll("tests/data/five/example.fll")
    env = ethoarena.friq.make("cartpole-v1")
    report = ethoarena.sst.run(seed=3)
"""

from . import _core
from . import five, friq, sst
from ._core import Error

__all__ = ["Error", "five", "friq", "sst"]

friq.register_with_gymnasium()
