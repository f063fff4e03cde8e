"""The registered strategies; importing this package registers them all (see :func:`vlncl.continual.base.register`).

The import order is the order methods are listed in: bounds, replay and
regularisation baselines, the meta-learners, then Dual-SR and its ablations.
"""

# isort: off
from . import finetune, joint, er, ewc, agem, perpr, esr, lamaml, dual_sr  # noqa: F401
# isort: on
