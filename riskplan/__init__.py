"""riskplan: risk-aware autonomous driving in interactive traffic.

Data flow, one sub-package per stage: maps -> prediction -> risk -> planning -> sim -> experiments -> viz.
"""

__version__ = "0.1.0"
