"""Closed-loop scenarios as data: one folder per scenario (SUMO net + scenario.yaml), see README.md here."""
