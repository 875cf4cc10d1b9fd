#!/usr/bin/python3
"""The real-grid benchmark, make eval-real (edenet_localization.evaluation.real_grids; usage: --help).

  scripts/real_grids.py config/suites/real/real_grids_v1.yaml --out docs/results/real_grids_v1
"""
import sys

from edenet_localization.evaluation.real_grids import main

if __name__ == "__main__":
    sys.exit(main())
