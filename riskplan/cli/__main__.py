"""``python -m riskplan.cli``."""

from riskplan.cli.app import main

main()
