"""The Strange Situation Test in one process (core/sst)."""

import json

from ._core import sst as _sst


def run(seed=1, scenario="", profile="", model=""):
    """Runs the whole test in process and returns report.json as a dict (docs/sst.md).

    Empty paths take the defaults (scenes/sst/standard.scenario, profiles/typical.profile,
    dog.model). Deterministic for a seed: the same dict as `ethoarena sst run --inprocess`.
    """
    return json.loads(_sst.run_report_json(int(seed), str(scenario), str(profile), str(model)))


__all__ = ["run"]
