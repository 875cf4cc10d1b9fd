#!/usr/bin/python3
"""Prints the README's results table from the committed results files
(edenet_localization.evaluation.readme_table).

  scripts/readme_table.py [docs/results/grounded_v1/results.json docs/results/cmu_v1/results.json]
"""
import sys

from edenet_localization.evaluation.readme_table import main

if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
